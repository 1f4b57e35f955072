// The closed loop of figure 10 on the open-loop model of figure 8 (eq. 9-10): with the
// allocation of eq. 11 the three loops decouple and follow eq. 12-13.
#include <gtest/gtest.h>

#include <cmath>

#include "example_model.hpp"
#include "flapsim/control/longitudinal.hpp"

using flapsim::MatX;
using flapsim::VecX;
namespace fc = flapsim::control;

TEST(Longitudinal, SpeedStepIsCriticallyDampedAndDecoupled) {
  const MatX S = control_test::example_S();
  const VecX q_eq = control_test::example_q_eq();
  const double m = 1.2, I = 0.02, a = 0.8, a_th = 1.3, dt = 1e-4;
  const fc::LongitudinalModel model = fc::longitudinal_model(S, q_eq, m, I, a, a_th);
  fc::LongitudinalController ctl(model);

  // Plant (eq. 9-10): forces from the gait departure and the body pitch; equilibrium forces 0.
  fc::LongitudinalState x, ref;
  double om = 0;
  ctl.update(ref, x, dt);  // at rest before the step
  ref.v_x = 1.0;           // speed step of 1 m/s
  double max_err = 0, max_other = 0;
  for (int k = 0; k * dt < 8.0; ++k) {
    const VecX q = ctl.update(ref, x, dt);
    VecX dq = q - q_eq;
    dq[0] += x.theta;  // eq. 10: absolute shoulder pitch
    const VecX F = S * dq;
    x.v_z += F[0] / m * dt;
    x.v_x += F[1] / m * dt;
    x.theta += om * dt + 0.5 * F[2] / I * dt * dt;
    om += F[2] / I * dt;
    const double t = (k + 1) * dt;
    max_err = std::max(max_err, std::abs(x.v_x - (1 - std::exp(-a * t) * (1 - a * t))));
    max_other = std::max({max_other, std::abs(x.v_z), std::abs(x.theta)});
  }
  // Tolerances: the hold's O(a dt) as in pid_test; the other channels only see round-off of
  // S S+ = I (1e-13) integrated over the run.
  EXPECT_LT(max_err, 2e-3);
  EXPECT_LT(max_other, 1e-9);
}
