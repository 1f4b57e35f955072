// Conservation: energy of a passive spring tree (and the RK4 convergence order of its error),
// momentum of a free-floating tree whose internal joints are prescribed.
#include <gtest/gtest.h>

#include "test_util.hpp"

using namespace flapsim;
using namespace flapsim::multibody;

namespace {

// Max |E(t) − E(0)| over [0, T] with RK4 step dt.
double energy_error(const Model& m, double dt, double T) {
  Data d(m);
  Loads L(m);
  State s(m);
  s.q << 0.8, -0.5, 0.1;
  s.qd << 0.0, 1.0, -0.5;
  Integrator integ(m);
  auto energy = [&] {
    forward_kinematics(m, s.q, s.qd, d);
    return kinetic_energy(m, d) + potential_energy(m, s.q, d);
  };
  const double E0 = energy();
  double worst = 0.0;
  const int n = static_cast<int>(std::lround(T / dt));
  for (int k = 0; k < n; ++k) {
    integ.step_rk4(m, {}, L, dt, s, d);
    worst = std::max(worst, std::abs(energy() - E0));
  }
  return worst;
}

}  // namespace

// Energy is conserved by the equations of motion; RK4's global error is O(dt⁴), so halving dt
// divides it by ~16 (or more while higher-order terms still weigh). Measured order over
// dt = 0.01 → 0.005 → 0.0025 s must be >= 4 − 0.3 on both halvings (the errors are far above
// round-off: the energy is ~10 J).
TEST(MultibodyEnergy, PassiveTreeConservesEnergyAtRk4Order) {
  const Model m = samples::passive_tree();
  const double e1 = energy_error(m, 0.01, 2.0), e2 = energy_error(m, 0.005, 2.0),
               e3 = energy_error(m, 0.0025, 2.0);
  const double order = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
  RecordProperty("energy_err_dt0.01", samples::sci(e1));
  RecordProperty("energy_err_dt0.005", samples::sci(e2));
  RecordProperty("energy_err_dt0.0025", samples::sci(e3));
  RecordProperty("order", samples::sci(order));
  RecordProperty("order2", samples::sci(order2));
  EXPECT_GE(order, 4.0 - 0.3) << "e1 " << e1 << " e2 " << e2;
  EXPECT_GE(order2, 4.0 - 0.3) << "e2 " << e2 << " e3 " << e3;
  EXPECT_LT(e2, 1e-6);  // J
}

namespace {
// Max relative drift of linear and angular momentum (about the origin) of a free-floating
// two-arm tree over `steps` RK4 steps of dt with the arms prescribed (4 Hz). Scales: Σ m|v_c|
// and Σ (|c × m v_c| + |I ω|) at t = 0.
void momentum_drift(const samples::TwoArmTree& t, int steps, double dt, double& dp, double& dh,
                    double& base_travel) {
  const Model& m = t.model;
  Data d(m);
  Loads L(m);
  State s(m);
  const PrescribedMotion motion = samples::arm_motion(t, 0.2, 0.6, 4.0);
  Integrator integ(m);
  integ.evaluate(m, motion, L, s, d);
  const Vec3 P0 = linear_momentum(m, d), H0 = angular_momentum(m, d, Vec3::Zero());
  double p_scale = 0.0, h_scale = 0.0;
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const double mass = m.frames[i].mass;
    if (mass == 0.0) continue;
    const Vec3 vc = point_velocity(d, static_cast<int>(i), m.frames[i].com);
    p_scale += mass * vc.norm();
    h_scale += (d.c_I[i].cross(mass * vc)).norm() + (d.Ic_I[i] * d.w_I[i]).norm();
  }
  dp = dh = 0.0;
  for (int k = 0; k < steps; ++k) {
    integ.step_rk4(m, motion, L, dt, s, d);
    forward_kinematics(m, s.q, s.qd, d);
    dp = std::max(dp, (linear_momentum(m, d) - P0).norm() / p_scale);
    dh = std::max(dh, (angular_momentum(m, d, Vec3::Zero()) - H0).norm() / h_scale);
  }
  base_travel = s.q.head<6>().norm();
}
}  // namespace

// Free-floating two-arm tree (no gravity, no damping), arms prescribed (4 Hz flapping): linear
// and angular momentum about the origin are conserved over 2 periods. RK4 at dt = 1e-4 s
// (ω dt = 2.5e-3) keeps the truncation error of these invariants near 1e-12; 1e-9 relative is
// the requirement.
TEST(MultibodyMomentum, FreeFloatingTreeWithPrescribedJointsConservesMomentum) {
  const auto t = samples::two_arm_tree(false, 0, false);
  double dp, dh, travel;
  momentum_drift(t, 5000, 1e-4, dp, dh, travel);
  RecordProperty("dP_rel", samples::sci(dp));
  RecordProperty("dH_rel", samples::sci(dh));
  EXPECT_LT(dp, 1e-9);
  EXPECT_LT(dh, 1e-9);
  EXPECT_GT(travel, 1e-3);  // the base did move
}

// Same with 2x3 massless spring/damper vanes linked by point springs, one of them across the two
// arms: vane springs, dampers and point springs are internal forces and the vanes carry no
// momentum, so the massive bodies' momentum is still conserved (same tolerance). With the arms
// prescribed, the base motion is then the same as without vanes; a spring force transmitted to
// only one end, or not along the line joining its points, would show as a drift.
TEST(MultibodyMomentum, ConservedWithMasslessVanesAndPointSprings) {
  const auto t = samples::two_arm_tree(false, 3, false);
  double dp, dh, travel;
  momentum_drift(t, 5000, 1e-4, dp, dh, travel);
  RecordProperty("dP_rel", samples::sci(dp));
  RecordProperty("dH_rel", samples::sci(dh));
  EXPECT_LT(dp, 1e-9);
  EXPECT_LT(dh, 1e-9);
  EXPECT_GT(travel, 1e-3);
}

// The integrator's own order: the state error at T = 1 s against a reference run at dt/16
// (whose error is 16⁴ ≈ 6.5e4 times smaller) halves by 2⁴ with dt. Order >= 4 − 0.3.
TEST(MultibodyRk4, StateErrorConvergesAtFourthOrder) {
  const Model m = samples::passive_tree();
  auto run = [&](double dt) {
    Data d(m);
    Loads L(m);
    State s(m);
    s.q << 0.8, -0.5, 0.1;
    s.qd << 0.0, 1.0, -0.5;
    Integrator integ(m);
    const int n = static_cast<int>(std::lround(1.0 / dt));
    for (int k = 0; k < n; ++k) integ.step_rk4(m, {}, L, dt, s, d);
    VecX y(2 * m.nq);
    y << s.q, s.qd;
    return y;
  };
  const VecX ref = run(0.01 / 16), y1 = run(0.01), y2 = run(0.005);
  const double e1 = (y1 - ref).norm(), e2 = (y2 - ref).norm();
  const double order = std::log2(e1 / e2);
  RecordProperty("state_err_dt0.01", samples::sci(e1));
  RecordProperty("state_err_dt0.005", samples::sci(e2));
  RecordProperty("order", samples::sci(order));
  EXPECT_GE(order, 4.0 - 0.3);
  EXPECT_LT(order, 4.0 + 0.5);  // not a higher-order scheme by accident
}
