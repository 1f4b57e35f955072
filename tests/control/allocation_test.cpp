// Pseudo-inverse allocation and pitch compensation (eq. 10-11).
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "example_model.hpp"
#include "flapsim/control/allocation.hpp"

using flapsim::MatX;
using flapsim::VecX;
namespace fc = flapsim::control;

TEST(Allocation, PseudoInverseIsARightInverse) {
  const MatX S = control_test::example_S();
  const MatX Sp = fc::pseudo_inverse(S);
  EXPECT_LT((S * Sp - MatX::Identity(3, 3)).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(Allocation, PseudoInverseSolutionHasTheSmallestNorm) {
  // Every solution of S dq = dF is S+ dF + n with n in the null space of S; S+ dF is orthogonal
  // to that null space, so adding any n makes the norm larger (section 4.3's argument).
  const MatX S = control_test::example_S();
  VecX dF(3);
  dF << 1.0, -0.4, 0.2;
  const VecX dq = fc::pseudo_inverse(S) * dF;
  Eigen::FullPivLU<MatX> lu(S);
  const MatX N = lu.kernel();  // 4 x 1
  ASSERT_EQ(N.cols(), 1);
  EXPECT_NEAR(N.col(0).dot(dq), 0.0, 1e-12 * dq.norm() * N.norm());
  for (double s : {-0.1, 0.01, 0.3}) EXPECT_GT((dq + s * N.col(0)).norm(), dq.norm());
}

TEST(Allocation, PitchCompensationCancelsTheBodyPitchInEq10) {
  // Eq. 10 with eq. 11: F = S (dq + theta e0) = S S+ dF = dF, whatever theta.
  const MatX S = control_test::example_S();
  const MatX Sp = fc::pseudo_inverse(S);
  VecX dF(3);
  dF << -0.7, 0.3, 0.05;
  for (double theta : {0.0, 0.05, -0.2}) {
    VecX dq = fc::allocate_gait(Sp, dF, theta);
    dq[0] += theta;
    EXPECT_LT((S * dq - dF).cwiseAbs().maxCoeff(), 1e-13) << theta;
  }
}

TEST(Allocation, RankDeficientSensitivityIsRejected) {
  MatX S = control_test::example_S();
  S.row(2) = 2 * S.row(0);  // M_Y no longer independent of F_Z
  EXPECT_THROW(fc::pseudo_inverse(S), std::invalid_argument);
  EXPECT_THROW(fc::pseudo_inverse(MatX::Zero(3, 4)), std::invalid_argument);
}
