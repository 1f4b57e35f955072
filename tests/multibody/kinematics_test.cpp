// Forward kinematics and Jacobians against finite differences on random trees.
#include <gtest/gtest.h>

#include "test_util.hpp"

using namespace flapsim;
using namespace flapsim::multibody;

// Central differences with h = 1e-6 have truncation error ~h²·|x'''| ~ 1e-12 and round-off
// ~eps·|x|/h ~ 1e-10 for positions of order 1 m: tolerance 1e-8.
TEST(Jacobian, PointJacobianMatchesFiniteDifferences) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Model m = samples::random_tree(seed, 12);
    Data d(m);
    const VecX q = samples::random_vec(m.nq, seed + 10, 1.0);
    const int frame = static_cast<int>(m.frames.size()) - 1;
    const Vec3 p(0.1, -0.2, 0.05);
    forward_kinematics(m, q, d);
    MatX J, Jf;
    point_jacobian(m, d, frame, p, J);
    frame_jacobian(m, d, frame, p, Jf);
    const double h = 1e-6;
    for (int c = 0; c < m.nq; ++c) {
      VecX qp = q, qm = q;
      qp[c] += h;
      qm[c] -= h;
      forward_kinematics(m, qp, d);
      const Vec3 xp = point_position(d, frame, p);
      const Mat3 Rp = d.R_I[frame];
      forward_kinematics(m, qm, d);
      const Vec3 xm = point_position(d, frame, p);
      const Mat3 Rm = d.R_I[frame];
      const Vec3 fd = (xp - xm) / (2 * h);
      EXPECT_LT((J.col(c) - fd).norm(), 1e-8) << "coord " << c;
      EXPECT_LT((Jf.block<3, 1>(3, c) - fd).norm(), 1e-8);
      // Angular column: skew(ω) = dR/dq Rᵀ.
      forward_kinematics(m, q, d);
      const Mat3 W = (Rp - Rm) / (2 * h) * d.R_I[frame].transpose();
      const Vec3 w(W(2, 1), W(0, 2), W(1, 0));
      EXPECT_LT((Jf.block<3, 1>(0, c) - w).norm(), 1e-8);
    }
  }
}

// Velocity = J q̇ (exact identity, round-off 1e-13) and acceleration = d/dt velocity along the
// straight path q(t) = q + t q̇ + t²/2 q̈ (central difference, h = 1e-5: error ~h²·|v'''| ~ 1e-9).
TEST(Kinematics, PointVelocityAndAccelerationMatchDerivatives) {
  const Model m = samples::random_tree(7, 12);
  Data d(m);
  const VecX q = samples::random_vec(m.nq, 11, 1.0), qd = samples::random_vec(m.nq, 12, 1.0),
             qdd = samples::random_vec(m.nq, 13, 1.0);
  const int frame = static_cast<int>(m.frames.size()) - 2;
  const Vec3 p(-0.1, 0.3, 0.2);
  forward_kinematics(m, q, qd, qdd, d);
  const Vec3 v = point_velocity(d, frame, p), a = point_acceleration(d, frame, p);
  MatX J;
  point_jacobian(m, d, frame, p, J);
  EXPECT_LT((J * qd - v).norm(), 1e-12);
  const double h = 1e-5;
  auto vel_at = [&](double t) {
    forward_kinematics(m, q + t * qd + 0.5 * t * t * qdd, qd + t * qdd, d);
    return point_velocity(d, frame, p);
  };
  auto pos_at = [&](double t) {
    forward_kinematics(m, q + t * qd + 0.5 * t * t * qdd, d);
    return point_position(d, frame, p);
  };
  EXPECT_LT(((vel_at(h) - vel_at(-h)) / (2 * h) - a).norm(), 1e-8);
  EXPECT_LT(((pos_at(h) - pos_at(-h)) / (2 * h) - v).norm(), 1e-8);
  // Round trip of a point through the frame.
  forward_kinematics(m, q, d);
  EXPECT_LT((to_frame(d, frame, point_position(d, frame, p)) - p).norm(), 1e-14);
}
