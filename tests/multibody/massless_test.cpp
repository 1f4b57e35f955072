// Massless first-order coordinates: C q̇ = τ_applied − K (q − q_rest), their generalised force
// as the Jacobian transpose of the loads on the massless subtree, and the reaction the parent
// feels.
#include <gtest/gtest.h>

#include "test_util.hpp"

using namespace flapsim;
using namespace flapsim::multibody;

// A massless frame on a spring/damper joint under a constant couple τ (a PointLoad moment along
// the joint axis): q(t) = q_rest + τ/K (1 − exp(−K t / C)). RK4 with λ dt = (K/C) dt = 0.05 has a
// per-step amplification error |R(−λdt) − e^{−λdt}| ≈ (λdt)⁵/120 = 2.6e-9, so after the
// relaxation the accumulated error is below 1e-7·τ/K: tolerance 1e-6·τ/K.
TEST(MultibodyMassless, RelaxesExponentiallyUnderConstantTorque) {
  const double K = 8.0, C = 0.04, q_rest = 0.1, tau = 0.3;
  ModelBuilder b;
  const int f =
      b.add_frame("vane", -1, JointType::Ry, Vec3(0.1, 0.2, 0.3), samples::rot(Vec3(1, 2, 3), 0.4));
  b.set_role(b.coord_of(f), Role::MasslessFirstOrder);
  b.set_joint_spring(b.coord_of(f), K, C, q_rest);
  const Model m = b.build();
  Data d(m);
  Loads L(m);
  State s(m);
  s.q[0] = q_rest;
  Integrator integ(m);
  ASSERT_EQ(integ.size(), 1);
  const double dt = 0.05 * C / K;
  double worst = 0.0;
  for (int n = 0; n < 400; ++n) {
    forward_kinematics(m, s.q, d);
    L.clear();  // couple along the current joint axis, at an arbitrary point of the frame
    L.add(f, Vec3(0.5, 0.1, 0.0), Vec3::Zero(), tau * d.axis_I[f]);
    integ.step_rk4(m, {}, L, dt, s, d);
    const double ref = q_rest + tau / K * (1.0 - std::exp(-K * s.t / C));
    worst = std::max(worst, std::abs(s.q[0] - ref));
  }
  EXPECT_LT(worst, 1e-6 * tau / K);
  RecordProperty("relax_err_rel", samples::sci(worst / (tau / K)));
  EXPECT_NEAR(s.q[0], q_rest + tau / K, 1e-6 * tau / K);  // 400 steps = 20 time constants
}

// In a tree of massless vanes linked by point springs and loaded by forces and couples, the
// first-order rate of each flap coordinate is (Σ Jᵀ F − K (q − q_rest)) / C with the point
// Jacobians of every load on the subtree: an independent evaluation, equal to round-off.
TEST(MultibodyMassless, RateIsJacobianTransposeBalance) {
  const auto t = samples::two_arm_tree(false, 4);
  const Model& m = t.model;
  ASSERT_EQ(m.nq, 18 + 16);
  Data d(m);
  Loads L(m);
  std::mt19937 g(4);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  State s(m);
  for (int c = 0; c < m.nq; ++c) s.q[c] = 0.5 * U(g);
  for (int f : t.vane_frames)
    L.add(f, Vec3(-0.1 * (1 + U(g)), 0, 0), Vec3(U(g), U(g), U(g)), Vec3(U(g), U(g), U(g)) * 0.01);
  hybrid_dynamics(m, s, VecX::Zero(m.nq), L, d);
  const VecX rate = d.rate;
  forward_kinematics(m, s.q, d);
  VecX Q = VecX::Zero(m.nq);
  MatX J;
  auto add_force = [&](int frame, const Vec3& p, const Vec3& F, const Vec3& M) {
    frame_jacobian(m, d, frame, p, J);
    Q += J.bottomRows<3>().transpose() * F + J.topRows<3>().transpose() * M;
  };
  for (const auto& pl : L.points) add_force(pl.frame, pl.p_frame, pl.f_I, pl.m_I);
  for (const auto& sp : m.springs) {
    const Vec3 xa = point_position(d, sp.frame_a, sp.p_a),
               xb = point_position(d, sp.frame_b, sp.p_b);
    const double Ls = (xb - xa).norm();
    const Vec3 Fa = sp.K * (Ls - sp.L0) * (xb - xa) / Ls;
    add_force(sp.frame_a, sp.p_a, Fa, Vec3::Zero());
    add_force(sp.frame_b, sp.p_b, -Fa, Vec3::Zero());
  }
  for (int c : m.massless) {
    const auto& co = m.coords[c];
    const double ref = (Q[c] - co.K * (s.q[c] - co.q_rest)) / co.C;
    EXPECT_NEAR(rate[c], ref, 1e-11 * (std::abs(ref) + 1.0)) << co.name;
  }
}

// The massless subtree passes its loads to its parent as a weld would: the free base's
// accelerations with massless vanes equal those of the same tree with the flap coordinates
// Locked at the same angles (the joint spring/damper torque is what the parent feels). Same
// equations, different code paths: round-off, 1e-10 relative.
TEST(MultibodyMassless, ParentFeelsLoadsAsThroughAWeld) {
  const auto t = samples::two_arm_tree(false, 3);
  const Model& m = t.model;
  ModelBuilder b(m);
  std::mt19937 g(9);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  State s(m);
  for (int c = 0; c < m.nq; ++c) s.q[c] = 0.4 * U(g);
  for (int c = 0; c < 18; ++c) s.qd[c] = U(g);
  for (int c : m.massless) b.set_role(c, Role::Locked, s.q[c]);
  const Model welded = b.build();
  Loads L(m);
  for (int f : t.vane_frames)
    L.add(f, Vec3(-0.15, 0, 0), Vec3(U(g), U(g), U(g)), Vec3(U(g), U(g), U(g)) * 0.01);
  L.add(t.hand[0], Vec3(0, 0.05, 0), Vec3(0.3, 0.2, -1.0));
  const VecX qdd_p = VecX::Constant(m.nq, 0.7);
  Data d(m), dw(welded);
  hybrid_dynamics(m, s, qdd_p, L, d);
  State sw = s;
  for (int c : m.massless) sw.qd[c] = 0.0;
  hybrid_dynamics(welded, sw, qdd_p, L, dw);
  for (int c : m.free) EXPECT_NEAR(d.qdd[c], dw.qdd[c], 1e-10 * dw.qdd.norm());
  for (int c = 0; c < 18; ++c) {
    if (m.coords[c].role == Role::Prescribed) {
      EXPECT_NEAR(d.tau[c], dw.tau[c], 1e-10 * dw.tau.norm());
    }
  }
  // The torque an actuator needs to hold a welded joint (beyond its spring) is what the damper
  // carries in the massless version: C q̇_m = −τ_weld.
  for (int c : m.massless)
    EXPECT_NEAR(m.coords[c].C * d.rate[c], -dw.tau[c], 1e-10 * (1.0 + std::abs(dw.tau[c])));
}

// A massless first-order coordinate whose rest value follows half of another coordinate
// (q_rest,eff = q_rest + gain·q_ref): at equilibrium under no load its rate vanishes exactly
// when q = q_rest + gain·q_ref.
TEST(MultibodyMassless, RestCouplingFollowsReferenceCoordinate) {
  ModelBuilder b;
  const int arm = b.add_frame("arm", -1, JointType::Rz);
  b.set_body(arm, 1.0, Vec3(0.1, 0, 0), Mat3::Identity() * 0.01);
  b.set_role(b.coord_of(arm), Role::Prescribed);
  const int flap = b.add_frame("vane", arm, JointType::Rx, Vec3(0.2, 0, 0));
  b.set_role(b.coord_of(flap), Role::MasslessFirstOrder);
  b.set_joint_spring(b.coord_of(flap), 8.0, 0.04, 0.05);
  b.set_rest_coupling(b.coord_of(flap), b.coord_of(arm), 0.5);
  const Model m = b.build();
  Data d(m);
  Loads L(m);
  State s(m);
  s.q << 0.6, 0.05 + 0.3;
  hybrid_dynamics(m, s, VecX::Zero(2), L, d);
  EXPECT_NEAR(d.rate[1], 0.0, 1e-14);
  s.q[1] = 0.0;
  hybrid_dynamics(m, s, VecX::Zero(2), L, d);
  EXPECT_NEAR(d.rate[1], -8.0 * (0.0 - 0.35) / 0.04, 1e-11);
}
