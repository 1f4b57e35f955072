// Verification runs of the bird's multibody model (cases multibody-momentum and feathers-spread,
// and the bird's tests): they run the bird without air and measure, they do not judge.
#pragma once

#include <array>
#include <cmath>

#include "flapsim/bird/bird.hpp"

namespace flapsim::validation {

/// Free-floating bird (6 free body coordinates), no gravity, no skeleton damping, wings on the
/// gait, RK4. The initial body velocity is chosen so that the total linear and angular momentum
/// are zero; both are then measured at every step.
struct MomentumReport {
  double max_linear = 0.0;     ///< max_t |p(t) − p(0)|, kg·m/s
  double max_angular = 0.0;    ///< max_t |L(t) − L(0)| about the origin of I, kg·m²/s
  double linear_scale = 0.0;   ///< max_t Σ_bodies |m v_c|, kg·m/s (momentum the wings carry)
  double angular_scale = 0.0;  ///< max_t Σ_bodies (|(c − 0) × m v_c| + |I_c ω|), kg·m²/s
  double com_drift = 0.0;      ///< max_t |c(t) − c(0)|, m
  double body_travel = 0.0;    ///< max_t |x_body(t) − x_body(0)|, m (the body does move)
  long steps = 0;
  int nq = 0;
  double rel_linear() const { return max_linear / linear_scale; }
  double rel_angular() const { return max_angular / angular_scale; }
};
/// multibody-momentum: max relative drift of the linear and the angular momentum. RK4 keeps the
/// invariants to O(dt^4): about 1e-11 at 2000 steps per period, so 1e-9 is the claim with margin.
inline constexpr double kMomentumTolerance = 1e-9;
/// Both drifts below the tolerance, and the body did recoil (conservation is not trivial).
bool passed(const MomentumReport& r, double tolerance = kMomentumTolerance);
MomentumReport momentum_check(const bird::AnatomySpec& a, const bird::GaitParams& g, bool feathers,
                              int periods, int steps_per_period);

/// Body fixed, no gravity, wings on the gait, feathers settled at t = 0 then integrated (RK4).
/// Over the last period: order of the feathers along the trailing edge and p3's alignment.
struct SpreadReport {
  /// Per neighbouring pair k = (feather k, feather k+1) = (outer, inner), both wings: minimum
  /// over time of (tip_outer − tip_inner)·û (m), û the unit vector from the inner to the outer
  /// feather's root. > 0: along the trailing edge the tips come in the order of their roots.
  std::array<double, bird::kFeathers - 1> min_tip_order{};
  /// Range over time of the signed angle (rad) from the inner to the outer shaft about the
  /// wing normal (> 0: the pair diverges toward the tips; < 0: it converges). Informative.
  std::array<double, bird::kFeathers - 1> min_angle{};
  std::array<double, bird::kFeathers - 1> max_angle{};
  /// Minimum over time and pairs of the distance (m) between neighbouring shafts projected on
  /// the wing plane (> 0: they never cross).
  double min_shaft_distance = 0.0;
  double max_p3_misalignment = 0.0;  ///< rad, angle between p3 and the hand axis
  double max_camber = 0.0;           ///< rad, largest |camber coordinate|
  double max_spread_change = 0.0;    ///< rad, largest |spread coordinate − its t = 0 value|
  double settle_rate = 0.0;          ///< rad/s left after settle_feathers
  long steps = 0;
};
/// feathers-spread: tips in root order for every pair, shafts never cross, p3 rigid on the hand
/// (misalignment below 1e-12 rad: round-off).
bool passed(const SpreadReport& r);
SpreadReport feather_spread_check(const bird::AnatomySpec& a, const bird::GaitParams& g,
                                  int periods, int steps_per_period);

/// Body fixed, no gravity, wings on the gait, feathers settled then integrated (RK4): over the
/// last period, the mean joint power (eq. 7, bird/power.hpp) and the mean power dissipated by the
/// feather dampers. For a periodic motion they are equal (kinetic energy, tendon and spring
/// energies return to their values), whatever the feathers do: an energy-consistency check of
/// torques, feathers and tendons together.
struct PowerBalanceReport {
  double P_mean = 0.0;       ///< W, (1/T) ∫ Σ τ q̇ dt over the last period
  double P_diss_mean = 0.0;  ///< W, (1/T) ∫ Σ C q̇_m² dt over the last period
  double P_max = 0.0;        ///< W, max |P(t)| over the last period
  long steps = 0;
  double rel_error() const { return std::abs(P_mean - P_diss_mean) / P_diss_mean; }
};
PowerBalanceReport power_balance_check(const bird::AnatomySpec& a, const bird::GaitParams& g,
                                       int periods, int steps_per_period);

}  // namespace flapsim::validation
