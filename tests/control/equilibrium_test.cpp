// Trim and minimum-power search on analytic force and power models.
#include <gtest/gtest.h>

#include <cmath>

#include "example_model.hpp"
#include "flapsim/control/equilibrium.hpp"
#include "flapsim/core/error.hpp"

using flapsim::MatX;
using flapsim::VecX;
namespace fc = flapsim::control;

TEST(Equilibrium, TrimsAMildlyNonlinearModelFromItsSensitivity) {
  // F(q) = S q + 3 |q|^2 (1, -0.5, 0.2) + F_bias: Newton-Broyden from the linear S converges
  // to the requested tolerance (1e-4 N) within the evaluation budget.
  const MatX S = control_test::example_S();
  VecX bias(3);
  bias << 5, -1, 0.3;
  VecX curv(3);
  curv << 1, -0.5, 0.2;
  int calls = 0;
  const fc::ForceModel F = [&](const VecX& q) {
    ++calls;
    return VecX(S * q + 3 * q.squaredNorm() * curv + bias);
  };
  fc::TrimOptions opt;
  opt.tolerance = VecX::Constant(3, 1e-4);
  opt.max_evaluations = 15;
  VecX q0 = VecX::Constant(4, 0.1);
  const fc::TrimResult r = fc::trim(F, q0, S, VecX::Zero(3), 1, opt);
  ASSERT_TRUE(r.converged) << r.evaluations;
  EXPECT_EQ(r.q[1], q0[1]);  // the held parameter did not move
  EXPECT_LT(F(r.q).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_EQ(r.evaluations + 1, calls);
}

TEST(Equilibrium, MinimumPowerOfALinearModelIsTheAnalyticOne) {
  // Linear F: the trimmed gait is affine in the held value h, q(h) = q_a + q_b h, so the power
  // P = |q - q*|^2 is a parabola in h with its minimum at h* = -q_b.(q_a - q*)/|q_b|^2; the
  // parabola through the sweep's best point and neighbours has its vertex there (round-off).
  const MatX S = control_test::example_S();
  VecX F0(3);
  F0 << -11.77, 0.37, 0.1;
  const fc::ForceModel F = [&](const VecX& q) { return VecX(F0 + S * q); };
  VecX q_star(4);
  q_star << 0.1, 0.09, 1.0, 0.5;
  const fc::PowerModel P = [&](const VecX& q) { return (q - q_star).squaredNorm(); };
  // q(h): held index 1; free columns 0, 2, 3.
  MatX J(3, 3);
  J << S.col(0), S.col(2), S.col(3);
  const VecX qa_free = J.lu().solve(-F0), qb_free = J.lu().solve(-S.col(1));
  VecX qa(4), qb(4);
  qa << qa_free[0], 0, qa_free[1], qa_free[2];
  qb << qb_free[0], 1, qb_free[1], qb_free[2];
  const double h_star = -qb.dot(qa - q_star) / qb.squaredNorm();

  fc::TrimOptions opt;
  opt.tolerance = VecX::Constant(3, 1e-9);
  std::vector<double> hs;
  for (int k = -3; k <= 3; ++k) hs.push_back(h_star + 0.013 + 0.02 * k);
  const fc::MinimumPower mp =
      fc::minimum_power_equilibrium(F, P, VecX::Zero(4), S, VecX::Zero(3), 1, hs, opt);
  ASSERT_GE(mp.best, 0);
  EXPECT_EQ(mp.best, 2);  // the sweep value nearest h* (h* + 0.013 - 0.02)
  EXPECT_NEAR(mp.vertex_value, h_star, 1e-7);
  for (const auto& pt : mp.sweep) EXPECT_TRUE(pt.trim.converged);
}

TEST(Equilibrium, BadProblemsAreRejected) {
  const fc::ForceModel F = [](const VecX& q) { return VecX(q.head(3)); };
  fc::TrimOptions opt;
  opt.tolerance = VecX::Constant(3, 1e-6);
  EXPECT_THROW(fc::trim(F, VecX::Zero(4), MatX::Zero(3, 4), VecX::Zero(3), 7, opt),
               std::invalid_argument);
  MatX S = MatX::Zero(3, 4);  // singular restricted Jacobian
  EXPECT_THROW(fc::trim(F, VecX::Ones(4), S, VecX::Zero(3), 3, opt), flapsim::RunError);
}
