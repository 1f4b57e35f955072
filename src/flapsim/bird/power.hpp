// bird: mechanical power of the wing joints (section 4.2); its period average (eq. 7) is
// control::PeriodAverage.
//
//   P(t) = Σ τ_i q̇_i   over the driven wing joints (shoulder ×3, elbow, wrist ×2, both wings)
//   P̄(t) = (1/T) ∫_{t−T}^{t} P dt′                                                   (eq. 7)
// Negative parts are included (energy stored and released without loss, section 4.2). The
// paper writes eq. 7 without the 1/T; the mean is what its power figures show (W).
//
// Twist work: s1's camber spring has its rest angle at ½ q_wY (appendix A) because the
// pronation twists the forearm where s1 sits. The multibody joint torque law applies the spring
// between forearm and feather only, so τ_wY from the dynamics does not contain the work of
// moving that rest angle. The wrist's pronation is what twists the forearm, so its power here
// includes it: P_wY += τ_s1 · g · q̇_wY, τ_s1 = −K (q_s1 − g q_wY) the spring torque on the
// feather, g = s1_rest_twist_gain. With it, P̄ equals the feathers' mean dissipation when the
// body is fixed (test BirdPower.MeanJointPowerEqualsFeatherDissipation); without it the
// balance misses ~0.15 %.
#pragma once

#include <array>

#include "flapsim/bird/bird.hpp"

namespace flapsim::bird {

/// Power (W) of one joint per wing: [side][joint], τ from multibody::hybrid_dynamics
/// (data.tau, N·m), q (rad) and q̇ (rad/s), all nq vectors. wY includes the twist work.
std::array<std::array<double, kWingJoints>, 2> joint_power(const Bird& b, const VecX& q,
                                                           const VecX& qd, const VecX& tau);
/// Total mechanical power (W) of the 12 wing joints.
double mechanical_power(const Bird& b, const VecX& q, const VecX& qd, const VecX& tau);
/// Power (W) dissipated by the feather dampers, Σ C q̇² (q̇ = multibody Data::rate).
double feather_dissipation(const Bird& b, const VecX& rate);

}  // namespace flapsim::bird
