// bird: joint power and its period average (eq. 7).
#include "flapsim/bird/power.hpp"

#include "flapsim/core/error.hpp"
#include "flapsim/multibody/dynamics.hpp"

namespace flapsim::bird {

std::array<std::array<double, kWingJoints>, 2> joint_power(const Bird& b, const VecX& q,
                                                           const VecX& qd, const VecX& tau) {
  FLAPSIM_CHECK(q.size() == b.model.nq && qd.size() == b.model.nq && tau.size() == b.model.nq,
                "joint_power: q, qd and tau must have nq entries");
  std::array<std::array<double, kWingJoints>, 2> p{};
  for (int side = 0; side < 2; ++side) {
    const WingIndex& w = b.wing[side];
    for (int j = 0; j < kWingJoints; ++j) {
      const int c = w.coord[j];
      p[side][j] = tau[c] * qd[c];
    }
    if (b.feathers) {  // twist work of the pronation on s1's spring (see power.hpp)
      const int c = w.feather[kS1].camber_coord;
      const double tau_s1 = multibody::joint_spring_force(b.model, c, q, 0.0);
      p[side][kWristY] += tau_s1 * b.anatomy.s1_rest_twist_gain * qd[w.coord[kWristY]];
    }
  }
  return p;
}

double mechanical_power(const Bird& b, const VecX& q, const VecX& qd, const VecX& tau) {
  double P = 0.0;
  for (const auto& w : joint_power(b, q, qd, tau))
    for (double x : w) P += x;
  return P;
}

double feather_dissipation(const Bird& b, const VecX& rate) {
  FLAPSIM_CHECK(rate.size() == b.model.nq, "feather_dissipation: rate must have nq entries");
  double P = 0.0;
  for (int c : b.model.massless) P += b.model.coords[c].C * rate[c] * rate[c];
  return P;
}

PeriodAverage::PeriodAverage(double period_s) : T_(period_s) {
  FLAPSIM_CHECK(period_s > 0.0, "PeriodAverage: period must be positive");
}

void PeriodAverage::add(double t, double value) {
  FLAPSIM_CHECK(s_.empty() || t > s_.back().first, "PeriodAverage: times must increase");
  s_.emplace_back(t, value);
  // Keep one sample at or before t − T so that the window is always covered.
  while (s_.size() > 2 && s_[1].first <= t - T_) s_.pop_front();
}

bool PeriodAverage::full() const {
  return s_.size() >= 2 && s_.front().first <= s_.back().first - T_ * (1.0 - 1e-12);
}

double PeriodAverage::mean() const {
  FLAPSIM_CHECK(full(), "PeriodAverage: less than one period of samples");
  const double t0 = s_.back().first - T_;
  double integral = 0.0;
  for (std::size_t i = 1; i < s_.size(); ++i) {
    double ta = s_[i - 1].first, fa = s_[i - 1].second;
    const double tb = s_[i].first, fb = s_[i].second;
    if (tb <= t0) continue;
    if (ta < t0) {  // cut the oldest interval at t0 (linear interpolation)
      fa += (fb - fa) * (t0 - ta) / (tb - ta);
      ta = t0;
    }
    integral += 0.5 * (fa + fb) * (tb - ta);
  }
  return integral / T_;
}

}  // namespace flapsim::bird
