// The fixed-body trim controller on analytic models: period by period it reaches the
// equilibrium of a nonlinear model from a wrong initial Jacobian, and a sweep of the held
// parameter starts each point from J's first-order prediction.
#include <gtest/gtest.h>

#include <cmath>

#include "example_model.hpp"
#include "flapsim/control/trim_controller.hpp"

using flapsim::MatX;
using flapsim::VecX;
namespace fc = flapsim::control;

namespace {

// F(q) = S q + 3 |q - q_eq|^2 (1, -0.5, 0.2) + bias: mildly nonlinear around q_eq.
VecX model(const VecX& q) {
  VecX curv(3);
  curv << 1, -0.5, 0.2;
  VecX bias(3);
  bias << 5, -1, 0.3;
  const VecX d = q - control_test::example_q_eq();
  return control_test::example_S() * q + 3 * d.squaredNorm() * curv + bias;
}

fc::TrimControllerOptions options() {
  fc::TrimControllerOptions o;
  o.tolerance = VecX::Constant(3, 1e-3);  // N, N, N m: far below the model's scale (~1-10)
  o.max_step_rad = 0.1;
  return o;
}

}  // namespace

TEST(TrimController, ReachesTheEquilibriumFromAWrongJacobian) {
  // J0 = S with every entry 30 % off (alternating signs). Newton with the wrong slope still
  // contracts, linearly; Broyden's update corrects J along the steps taken and needs fewer.
  MatX J0 = control_test::example_S();
  for (int i = 0; i < J0.size(); ++i) J0.data()[i] *= (i % 2 ? 1.3 : 0.7);
  auto solve = [&](bool broyden, int& updates) {
    fc::TrimControllerOptions o = options();
    o.broyden = broyden;
    fc::TrimController c(J0, 1, VecX::Zero(3), o);
    VecX q = control_test::example_q_eq();
    updates = 0;
    while (!c.converged(model(q)) && updates < 60) q = c.correct(q, model(q)), ++updates;
    EXPECT_TRUE(c.converged(model(q))) << (broyden ? "Broyden" : "fixed J");
    EXPECT_EQ(q[1], control_test::example_q_eq()[1]);  // the held parameter stays
    EXPECT_EQ(c.broyden_updates() > 0, broyden);
    return q;
  };
  int with = 0, without = 0;
  solve(true, with);
  solve(false, without);
  EXPECT_LT(with, without) << with << " updates with Broyden, " << without << " without";
}

TEST(TrimController, MovingTheHeldParameterPredictsTheNextEquilibrium) {
  // On the linear part the prediction is exact: after convergence at one held value, the
  // predicted gait at the next one misses the equilibrium only by the curvature term.
  fc::TrimController c(control_test::example_S(), 1, VecX::Zero(3), options());
  VecX q = control_test::example_q_eq();
  for (int k = 0; k < 20 && !c.converged(model(q)); ++k) q = c.correct(q, model(q));
  ASSERT_TRUE(c.converged(model(q)));
  c.observe(q, model(q));  // the measurement at the converged gait (what the run reports)
  const double step = 2.0 * M_PI / 180;
  const VecX before = model(q);
  const VecX q_next = c.move_held(q, q[1] + step);
  EXPECT_DOUBLE_EQ(q_next[1], q[1] + step);
  // Without the prediction the residual would be S's A_sY column times the step.
  const double naive = (control_test::example_S().col(1) * step).cwiseAbs().maxCoeff();
  EXPECT_LT(model(q_next).cwiseAbs().maxCoeff(), 0.2 * naive + before.cwiseAbs().maxCoeff());
}

TEST(TrimController, TheStepIsLimitedToTheTrustRegion) {
  fc::TrimControllerOptions o = options();
  o.max_step_rad = 0.01;
  fc::TrimController c(control_test::example_S(), 1, VecX::Constant(3, 100.0), o);
  const VecX q = control_test::example_q_eq();
  const VecX next = c.correct(q, model(q));
  EXPECT_NEAR((next - q).cwiseAbs().maxCoeff(), 0.01, 1e-15);
}
