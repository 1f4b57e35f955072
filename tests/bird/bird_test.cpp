// The bird's tree: masses, geometry, mirror symmetry, feather couplings, the joint power
// (momentum conservation, feather spreading and the power balance: checks_test.cpp).
#include "flapsim/bird/bird.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "flapsim/bird/power.hpp"
#include "flapsim/multibody/dynamics.hpp"
#include "flapsim/multibody/energy.hpp"
#include "flapsim/multibody/kinematics.hpp"

namespace fb = flapsim::bird;
namespace mb = flapsim::multibody;
using flapsim::kDegToRad;
using flapsim::Vec3;
using flapsim::VecX;

namespace {
fb::GaitParams fig6() {
  return {5 * kDegToRad, 2 * kDegToRad, 60 * kDegToRad, 30 * kDegToRad, 4.0};
}
fb::Bird make(bool feathers, double g = 0.0) {
  fb::BirdSpec s;
  s.feathers = feathers;
  s.gravity_I = Vec3(0, 0, g);
  return fb::build_bird(s);
}
}  // namespace

TEST(Bird, TotalMassIs1200Grams) {
  EXPECT_NEAR(make(false).model.total_mass(), 1.2, 1e-14);
  EXPECT_NEAR(make(true).model.total_mass(), 1.2, 1e-14);  // feathers are massless
}

TEST(Bird, CoordinateCounts) {
  const fb::Bird r = make(false), f = make(true);
  EXPECT_EQ(r.model.nq, 18);              // 6 body + 2 x 6 wing joints
  EXPECT_EQ(f.model.nq, 18 + 2 * 6 * 2);  // + 6 compliant feathers x 2 rotations x 2 wings
  EXPECT_EQ(static_cast<int>(f.model.massless.size()), 24);
  EXPECT_EQ(static_cast<int>(f.model.springs.size()), 2 * 6 + 1);  // tendons + s4–s4
}

TEST(Bird, ExtendedWingLiesAlongTheSpan) {
  const fb::Bird b = make(true);
  mb::Data d(b.model);
  mb::forward_kinematics(b.model, b.model.neutral_q(), d);
  const fb::AnatomySpec& a = b.anatomy;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1 : -1;
    const Vec3 sh = fb::shoulder_position(b, d, side);
    EXPECT_NEAR((sh - Vec3(a.shoulder_B.x(), s * a.shoulder_B.y(), 0)).norm(), 0, 1e-15);
    EXPECT_NEAR((fb::elbow_position(b, d, side) - sh - Vec3(0, s * a.l_arm, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR(
        (fb::wrist_position(b, d, side) - sh - Vec3(0, s * (a.l_arm + a.l_forearm), 0)).norm(), 0,
        1e-15);
    const double span = a.l_arm + a.l_forearm + a.l_hand + a.feathers[fb::kP3].length;
    EXPECT_NEAR((fb::wingtip_position(b, d, side) - sh - Vec3(0, s * span, 0)).norm(), 0, 1e-15);
    // At zero spread s4 leaves the shoulder backward, turned inboard by its rest angle β.
    const Vec3 s4 = fb::feather_tip(b, d, side, fb::kS4) - sh;
    const double beta = a.feathers[fb::kS4].rest_spread, l4 = a.feathers[fb::kS4].length;
    EXPECT_NEAR((s4 - l4 * Vec3(-std::cos(beta), -s * std::sin(beta), 0)).norm(), 0, 1e-15);
  }
}

TEST(Bird, PositiveFlapMovesBothWingsDown) {
  const fb::Bird b = make(false);
  VecX q = b.model.neutral_q();
  for (int side = 0; side < 2; ++side) q[b.wing[side].coord[fb::kShoulderX]] = 0.3;
  mb::Data d(b.model);
  mb::forward_kinematics(b.model, q, d);
  EXPECT_GT(fb::wingtip_position(b, d, 0).z(), 0.05);
  EXPECT_GT(fb::wingtip_position(b, d, 1).z(), 0.05);
  // Positive sweep (shoulder Z) folds the wing back; negative elbow Z folds the forearm forward.
  q.setZero();
  q[b.wing[0].coord[fb::kShoulderZ]] = 0.3;
  q[b.wing[1].coord[fb::kShoulderZ]] = 0.3;
  mb::forward_kinematics(b.model, q, d);
  for (int side = 0; side < 2; ++side)
    EXPECT_LT(fb::wingtip_position(b, d, side).x() - fb::shoulder_position(b, d, side).x(), -0.05);
}

// The left wing with the same coordinates is the mirror image of the right one through XZ.
TEST(Bird, LeftWingIsTheMirrorImageOfTheRight) {
  const fb::Bird b = make(true);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VecX q = b.model.neutral_q();
  for (int j = 0; j < fb::kWingJoints; ++j) q[b.wing[0].coord[j]] = q[b.wing[1].coord[j]] = u(rng);
  for (int k = 0; k < fb::kFeathers; ++k) {
    const fb::FeatherIndex &r = b.wing[0].feather[k], &l = b.wing[1].feather[k];
    if (r.spread_coord < 0) continue;
    q[r.spread_coord] = q[l.spread_coord] = 0.3 * u(rng);
    q[r.camber_coord] = q[l.camber_coord] = 0.3 * u(rng);
  }
  mb::Data d(b.model);
  mb::forward_kinematics(b.model, q, d);
  auto mirror = [](Vec3 x) { return Vec3(x.x(), -x.y(), x.z()); };
  EXPECT_NEAR((fb::wrist_position(b, d, 1) - mirror(fb::wrist_position(b, d, 0))).norm(), 0, 1e-15);
  for (int k = 0; k < fb::kFeathers; ++k)
    EXPECT_NEAR((fb::feather_tip(b, d, 1, k) - mirror(fb::feather_tip(b, d, 0, k))).norm(), 0,
                1e-15)
        << fb::feather_name(k);
}

TEST(Bird, S1CamberRestIsHalfThePronation) {
  const fb::Bird b = make(true);
  VecX q = b.model.neutral_q();
  q[b.wing[0].coord[fb::kWristY]] = 0.2;
  const int c = b.wing[0].feather[fb::kS1].camber_coord;
  q[c] = 0.1;  // half of q_wY: the spring is at rest
  EXPECT_NEAR(mb::joint_spring_force(b.model, c, q, 0.0), 0.0, 1e-15);
  q[c] = 0.0;
  EXPECT_NEAR(mb::joint_spring_force(b.model, c, q, 0.0), 8.0 * 0.1, 1e-14);
  // s2's rest stays 0.
  EXPECT_NEAR(mb::joint_spring_force(b.model, b.wing[0].feather[fb::kS2].camber_coord, q, 0.0), 0.0,
              1e-15);
}

// Energy balance with the body fixed and no gravity: the joint power is the rate of change of
// the kinetic energy, P = Σ τ q̇ = dT/dt (rigid skeleton, no feathers).
TEST(BirdPower, JointPowerIsRateOfKineticEnergy) {
  const fb::Bird b = make(false);
  const fb::Gait g(fig6());
  const mb::PrescribedMotion motion = fb::gait_motion(b, g, g);
  mb::Integrator integ(b.model);
  mb::Loads loads(b.model);
  mb::Data d(b.model);
  auto T_and_P = [&](double t, double& T, double& P) {
    mb::State s(b.model);
    s.t = t;
    integ.evaluate(b.model, motion, loads, s, d);
    P = fb::mechanical_power(b, s.q, s.qd, d.tau);
    mb::forward_kinematics(b.model, s.q, s.qd, d);
    T = mb::kinetic_energy(b.model, d);
  };
  const double h = 1e-6;
  for (double t = 0.01; t < 0.26; t += 0.0213) {
    double Tp, Tm, T0, Pp, Pm, P0;
    T_and_P(t + h, Tp, Pp);
    T_and_P(t - h, Tm, Pm);
    T_and_P(t, T0, P0);
    // Central difference error h²/6 |T'''| ~ 1e-12 · (ω³ T ~ 1e4) : 1e-8 W; scale |P| ~ 1 W.
    EXPECT_NEAR(P0, (Tp - Tm) / (2 * h), 1e-6) << t;
  }
}
