// The validation experiments of validation/multibody_checks.hpp at the defaults of the
// validation cases, judged with the cases' tolerances.
#include <gtest/gtest.h>

#include "flapsim/validation/multibody_checks.hpp"
#include "test_util.hpp"

using namespace flapsim;
using namespace flapsim::multibody;
namespace val = flapsim::validation;

// RK4: global error O(dt⁴); the energy error must converge at that order.
TEST(MultibodyChecks, EnergyConvergenceOrderOfPassiveTree) {
  const Model m = samples::passive_tree();
  State s0(m);
  s0.q << 0.8, -0.5, 0.1;
  s0.qd << 0.0, 1.0, -0.5;
  const auto r = val::energy_convergence(m, s0, 0.01, 3, 2.0);
  ASSERT_EQ(r.order.size(), 2u);
  for (double o : r.order) EXPECT_GE(o, val::kEnergyMinOrder);
  EXPECT_TRUE(val::passed(r));
  EXPECT_LT(r.max_error.back(), 1e-8 * std::abs(r.E0) + 1e-8);
  EXPECT_FALSE(r.t.empty());
}

// Exact algorithms at the same state: round-off only.
TEST(MultibodyChecks, InverseOfForwardAndMassMatrix) {
  const auto r = val::inverse_check(3, 14, 400, 1e-3, 20, 10);
  EXPECT_EQ(r.trajectory_samples, 20);
  EXPECT_LT(r.max_torque_error_rel, val::kInverseTorqueTolerance);
  EXPECT_LT(r.max_asymmetry_rel, val::kMassMatrixAsymmetryTolerance);
  EXPECT_GT(r.min_eigenvalue_rel, 0.0);
  EXPECT_LT(r.max_kinetic_error_rel, val::kInverseEnergyTolerance);
  EXPECT_TRUE(val::passed(r));
}

// Closed forms (errors expected ~1e-11, see analytic_test.cpp).
TEST(MultibodyChecks, ClosedFormCases) {
  const auto p = val::pendulum_period(2.0, 1.0, 0.03, 1e-3, 9.81, 1e-3);
  EXPECT_GT(p.period, 0.0);
  EXPECT_LT(std::abs(p.rel_error), val::kAnalyticTolerance);
  const auto q = val::torque_free_precession(0.02, 0.035, 1.3, 9.0, 1e-3, 2.0);
  EXPECT_LT(std::abs(q.rel_error), val::kAnalyticTolerance);
  EXPECT_TRUE(val::passed(p, q));
  EXPECT_GT(q.rate * 2.0, 2 * kPi);  // several turns measured
}
