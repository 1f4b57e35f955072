// Equilibrium (trim) of the fixed-body flier and the minimum-power equilibrium (section 4.2,
// figure 7). A force model maps a gait q (rad) to the period-averaged net forces (what the
// coupled simulation measures over the 4th period, minus the targets' weight and drag); one
// gait parameter is held at a given value and the others are solved for F(q) = F_target by
// Newton steps whose Jacobian starts from the sensitivity matrix and is updated by Broyden's
// rank-one formula (each evaluation is a whole simulation: no finite differences).
// The minimum-power equilibrium repeats the trim over values of the held parameter and keeps
// the lowest power (the paper sweeps A_sY and keeps 5 deg).
#pragma once

#include <functional>
#include <vector>

#include "flapsim/core/types.hpp"

namespace flapsim::control {

using ForceModel = std::function<VecX(const VecX& q_rad)>;
using PowerModel = std::function<double(const VecX& q_rad)>;

struct TrimOptions {
  int max_evaluations = 12;
  VecX tolerance;  ///< per output |F - F_target| (units of the outputs); all must hold
};

struct TrimResult {
  VecX q;  ///< gait at the last evaluation (rad)
  VecX F;  ///< forces there
  int evaluations = 0;
  bool converged = false;
};

/// Solves F(q) = F_target with q[held] fixed at q0[held]; the free parameters are all others and
/// must be as many as the outputs. S0: initial Jacobian (outputs x parameters).
TrimResult trim(const ForceModel& F, const VecX& q0, const MatX& S0, const VecX& F_target, int held,
                const TrimOptions& options);

struct EquilibriumPoint {
  double held_value = 0;  ///< value of the held parameter (rad)
  TrimResult trim;
  double power_W = 0;  ///< period-averaged power at the trimmed gait (W), NaN if unconverged
};

struct MinimumPower {
  std::vector<EquilibriumPoint> sweep;
  int best = -1;            ///< index in sweep of the lowest power among converged trims
  double vertex_value = 0;  ///< held value at the vertex of the parabola through best and its
                            ///< neighbours (an estimate between sweep points; = best's at ends)
};

/// Trims at each held value (starting each from the previous trimmed gait) and picks the
/// minimum power. Throws RunError if no trim converges.
MinimumPower minimum_power_equilibrium(const ForceModel& F, const PowerModel& P, const VecX& q0,
                                       const MatX& S0, const VecX& F_target, int held,
                                       const std::vector<double>& held_values,
                                       const TrimOptions& options);

}  // namespace flapsim::control
