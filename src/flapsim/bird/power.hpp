// bird: mechanical power of the wing joints (section 4.2) and its period average (eq. 7).
//
//   P(t) = Σ τ_i q̇_i   over the driven wing joints (shoulder ×3, elbow, wrist ×2, both wings)
//   P̄(t) = (1/T) ∫_{t−T}^{t} P dt′                                                   (eq. 7)
// Negative parts are included (energy stored and released without loss, section 4.2). The
// paper writes eq. 7 without the 1/T; the mean is what its power figures show (W).
#pragma once

#include <array>
#include <deque>

#include "flapsim/bird/bird.hpp"

namespace flapsim::bird {

/// Power (W) of one joint per wing: [side][joint], τ from multibody::hybrid_dynamics
/// (data.tau, N·m) and q̇ (rad/s), both nq vectors.
std::array<std::array<double, kWingJoints>, 2> joint_power(const Bird& b, const VecX& qd,
                                                           const VecX& tau);
/// Total mechanical power (W) of the 12 wing joints.
double mechanical_power(const Bird& b, const VecX& qd, const VecX& tau);

/// Running mean over the last period T (eq. 7) of samples (t, value), trapezoidal rule.
/// Samples must come in increasing time; the window is exact when T is a multiple of the
/// sample spacing, otherwise the oldest interval is cut linearly.
class PeriodAverage {
 public:
  explicit PeriodAverage(double period_s);
  void add(double t, double value);
  /// Mean over [t_last − T, t_last]; requires full() (a whole period of samples).
  double mean() const;
  bool full() const;
  double period() const { return T_; }

 private:
  double T_;
  std::deque<std::pair<double, double>> s_;
};

}  // namespace flapsim::bird
