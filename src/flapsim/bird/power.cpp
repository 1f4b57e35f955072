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

}  // namespace flapsim::bird
