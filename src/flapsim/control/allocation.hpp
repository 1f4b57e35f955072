// Allocation of the controllers' force demand to the gait (section 4.3, eq. 10-11).
// S (3 x 4, eq. 8) has more columns than rows: of the gait changes dq with S dq = dF the
// pseudo-inverse S+ = S^T (S S^T)^-1 gives the one of smallest norm, i.e. the smallest departure
// from the minimum-power equilibrium. The body's mean pitch theta_bar acts like the shoulder's
// mean pitch q0_sY (eq. 10), so it is subtracted from that parameter (eq. 11).
#pragma once

#include "flapsim/core/types.hpp"

namespace flapsim::control {

/// S+ = S^T (S S^T)^-1 for S of full row rank (rows <= columns). Throws std::invalid_argument
/// if S S^T is singular to within rcond_min (reciprocal condition number).
MatX pseudo_inverse(const MatX& S, double rcond_min = 1e-12);

/// Eq. 11: dq = S+ dF - theta_bar_rad e_pitch, with e_pitch the unit vector of the pitch
/// parameter (q0_sY, index 0 in the paper's ordering). dF in the outputs' units (N, N, N m),
/// theta_bar_rad the period-averaged body pitch (rad, nose up > 0 about the body Y axis as in
/// the paper's eq. 10). Returns the gait change (rad) from the equilibrium.
VecX allocate_gait(const MatX& S_pinv, const VecX& dF, double theta_bar_rad, int pitch_index = 0);

}  // namespace flapsim::control
