// Identification of S (eq. 8, section 4.2) on synthetic data with a known answer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "example_model.hpp"
#include "flapsim/control/sensitivity.hpp"

using flapsim::MatX;
using flapsim::VecX;
namespace fc = flapsim::control;

namespace {
// Deterministic "noise" in [-1, 1): mt19937's raw output is specified by the standard, so
// the same on every platform (unlike its distributions).
double noise(int k) {
  std::mt19937 g(1234u + static_cast<unsigned>(k));
  return 2.0 * g() / 4294967296.0 - 1.0;
}
}  // namespace

TEST(Sensitivity, SweepsOfALinearModelRecoverSExactly) {
  const MatX S = control_test::example_S();
  const VecX q_eq = control_test::example_q_eq();
  VecX F0(3);
  F0 << -11.77, 0.37, 0.0;
  std::vector<fc::Sweep> sweeps;
  for (int p = 0; p < 4; ++p) {
    fc::Sweep sw;
    sw.parameter = p;
    for (int k = -2; k <= 2; ++k) {
      VecX q = q_eq;
      q[p] += 0.03 * k;
      sw.values.push_back(q[p]);
      sw.forces.push_back(F0 + S * (q - q_eq));
    }
    sweeps.push_back(sw);
  }
  const fc::Sensitivity id = fc::sensitivity_matrix(sweeps, 4);
  EXPECT_LT((id.S - S).cwiseAbs().maxCoeff(), 1e-11);  // round-off of the sums
  for (const auto& col : id.fits)
    for (const auto& f : col) EXPECT_NEAR(f.r2, 1.0, 1e-12);
}

TEST(Sensitivity, NoisySlopesLieWithinTheirStandardErrors) {
  // y = 2 + 5 x + noise: the fitted slope is within 3 standard errors of 5 (a 3-sigma check on
  // fixed pseudo-noise; the stderr formula is the textbook sqrt(SSE/(n-2)/Sxx)).
  std::vector<double> x, y;
  for (int k = 0; k < 11; ++k) x.push_back(0.1 * k), y.push_back(2 + 5 * x.back() + noise(k));
  const fc::LineFit f = fc::fit_line(x, y);
  EXPECT_GT(f.slope_stderr, 0);
  EXPECT_LT(std::abs(f.slope - 5), 3 * f.slope_stderr);
  EXPECT_LT(f.r2, 1.0);
}

TEST(Sensitivity, LeastSquaresOnAJointDesignRecoversSAndF0) {
  const MatX S = control_test::example_S();
  VecX q_ref = VecX::Constant(4, 0.2), F0(3);
  F0 << -10, 1, 0.2;
  std::vector<VecX> q, F;
  for (int k = 0; k < 12; ++k) {
    VecX dq(4);
    for (int p = 0; p < 4; ++p) dq[p] = 0.05 * noise(7 * k + p);
    q.push_back(q_ref + dq);
    F.push_back(F0 + S * dq);
  }
  VecX F0_fit;
  const MatX S_fit = fc::sensitivity_matrix_least_squares(q, F, q_ref, &F0_fit);
  EXPECT_LT((S_fit - S).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((F0_fit - F0).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Sensitivity, BadDesignsAreRejected) {
  EXPECT_THROW(fc::fit_line({1.0, 1.0}, {2.0, 3.0}), std::invalid_argument);
  std::vector<fc::Sweep> one(1);
  one[0].values = {0, 1};
  one[0].forces = {VecX::Zero(3), VecX::Ones(3)};
  EXPECT_THROW(fc::sensitivity_matrix(one, 4), std::invalid_argument);  // sweeps missing
  // All samples on one line in parameter space: q does not span the parameters.
  std::vector<VecX> q, F;
  for (int k = 0; k < 8; ++k) q.push_back(VecX::Constant(4, 0.1 * k)), F.push_back(VecX::Zero(3));
  EXPECT_THROW(fc::sensitivity_matrix_least_squares(q, F, VecX::Zero(4)), std::invalid_argument);
}
