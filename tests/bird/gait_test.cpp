// Gait (eq. 6, table 1, section 4.1): relations, phases, analytic derivatives, smoothness of
// parameter changes.
#include "flapsim/bird/gait.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "flapsim/core/types.hpp"

namespace fb = flapsim::bird;
using flapsim::kDegToRad;
using flapsim::kPi;

namespace {
// Figure 6's independent parameters.
fb::GaitParams fig6() {
  return {5 * kDegToRad, 2 * kDegToRad, 60 * kDegToRad, 30 * kDegToRad, 4.0};
}
}  // namespace

TEST(Gait, WristZIsMinusElbowZAtAllTimes) {
  fb::Gait g(fig6());
  g.set_target(0.3, {8 * kDegToRad, 4 * kDegToRad, 50 * kDegToRad, 25 * kDegToRad, 4.5});
  for (double t = 0; t < 1.0; t += 0.0137) {
    const fb::WingMotion m = g.motion(t);
    // Exact identity of the construction: equal up to one rounding of sin (1e-15 rad).
    EXPECT_NEAR(m.q[fb::kWristZ], -m.q[fb::kElbowZ], 1e-14) << t;
    EXPECT_NEAR(m.qd[fb::kWristZ], -m.qd[fb::kElbowZ], 1e-12) << t;
    EXPECT_NEAR(m.qdd[fb::kWristZ], -m.qdd[fb::kElbowZ], 1e-9) << t;
  }
}

TEST(Gait, HarmonicsFollowSection41Relations) {
  const fb::GaitParams p = fig6();
  const fb::Harmonics h = fb::harmonics(p, {});
  EXPECT_DOUBLE_EQ(h.q0[fb::kShoulderX], 0.0);
  EXPECT_DOUBLE_EQ(h.A[fb::kShoulderX], p.A_sX);
  EXPECT_DOUBLE_EQ(h.A[fb::kShoulderZ], 0.5 * p.A_sX);
  EXPECT_DOUBLE_EQ(h.q0[fb::kElbowZ], -0.75 * p.A_sX);
  EXPECT_DOUBLE_EQ(h.A[fb::kElbowZ], 0.75 * p.A_sX);
  EXPECT_DOUBLE_EQ(h.q0[fb::kWristZ], 0.75 * p.A_sX);
  EXPECT_DOUBLE_EQ(h.A[fb::kWristZ], 0.75 * p.A_sX);
  EXPECT_DOUBLE_EQ(h.q0[fb::kWristY], 0.0);
  EXPECT_DOUBLE_EQ(h.A[fb::kWristY], 0.083 * p.A_sX);
  EXPECT_DOUBLE_EQ(h.q0[fb::kShoulderY], p.q0_sY);
  EXPECT_DOUBLE_EQ(h.A[fb::kShoulderY], p.A_sY);
  EXPECT_DOUBLE_EQ(h.q0[fb::kShoulderZ], p.q0_sZ);
  EXPECT_DOUBLE_EQ(h.phase[fb::kShoulderX], 0.0);
  EXPECT_DOUBLE_EQ(h.phase[fb::kShoulderY], -kPi / 2);
  EXPECT_DOUBLE_EQ(h.phase[fb::kShoulderZ], -kPi / 2);
  EXPECT_DOUBLE_EQ(h.phase[fb::kElbowZ], kPi / 2);
  EXPECT_DOUBLE_EQ(h.phase[fb::kWristZ], -kPi / 2);
  EXPECT_DOUBLE_EQ(h.phase[fb::kWristY], -kPi / 2);
}

TEST(Gait, TimeZeroIsMidDownstrokeWithWingFullyExtended) {
  const fb::GaitParams p = fig6();
  const fb::WingMotion m = fb::Gait(p).motion(0.0);
  const double w = 2 * kPi * p.f;
  // Flap angle zero and increasing at its maximum rate (+X rotation moves the right wing down).
  EXPECT_NEAR(m.q[fb::kShoulderX], 0.0, 1e-15);
  EXPECT_NEAR(m.qd[fb::kShoulderX], p.A_sX * w, 1e-12);
  // Largest span: elbow and wrist straight, sweep at its minimum q0_sZ − A_sZ (here 0).
  EXPECT_NEAR(m.q[fb::kElbowZ], 0.0, 1e-15);
  EXPECT_NEAR(m.q[fb::kWristZ], 0.0, 1e-15);
  EXPECT_NEAR(m.q[fb::kShoulderZ], p.q0_sZ - 0.5 * p.A_sX, 1e-15);
  EXPECT_NEAR(m.qd[fb::kShoulderZ], 0.0, 1e-12);
  // Follow the flow: pitch and pronation at their minimum (most negative) mid-downstroke.
  EXPECT_NEAR(m.q[fb::kShoulderY], p.q0_sY - p.A_sY, 1e-15);
  EXPECT_NEAR(m.q[fb::kWristY], -0.083 * p.A_sX, 1e-15);
  // Mid-upstroke (t = T/2): most folded.
  const fb::WingMotion u = fb::Gait(p).motion(0.5 / p.f);
  EXPECT_NEAR(u.q[fb::kElbowZ], -1.5 * p.A_sX, 1e-12);
  EXPECT_NEAR(u.q[fb::kShoulderZ], p.q0_sZ + 0.5 * p.A_sX, 1e-12);
}

// Central differences of q and qd against the analytic qd and qdd, at constant parameters and
// inside overlapping transitions (amplitude, mean and frequency changing together).
TEST(Gait, AnalyticDerivativesMatchFiniteDifferences) {
  fb::Gait g(fig6(), {}, 0.2);
  g.set_target(0.31, {10 * kDegToRad, 5 * kDegToRad, 45 * kDegToRad, 20 * kDegToRad, 5.0});
  g.set_target(0.40, {0 * kDegToRad, 3 * kDegToRad, 70 * kDegToRad, 35 * kDegToRad, 3.5});
  const double h = 1e-5;
  double worst = 0;
  for (double t = 0.05; t < 1.0; t += 0.0123) {
    const fb::WingMotion m = g.motion(t), mp = g.motion(t + h), mm = g.motion(t - h);
    for (int j = 0; j < fb::kWingJoints; ++j) {
      // Truncation error h²/6 |q'''| with |q'''| <~ A ω³ ~ 1.2e6 rad/s³ (ω ≈ 31): 2e-5; the
      // rounding error ε|q|/h ~ 1e-11. Tolerance 1e-4 relative to ω|q̇|-scale values.
      const double e1 = std::abs((mp.q[j] - mm.q[j]) / (2 * h) - m.qd[j]);
      const double e2 = std::abs((mp.qd[j] - mm.qd[j]) / (2 * h) - m.qdd[j]);
      EXPECT_LT(e1, 1e-4) << "joint " << j << " t " << t;
      EXPECT_LT(e2, 1e-2) << "joint " << j << " t " << t;
      worst = std::max(worst, e2 / (1.0 + std::abs(m.qdd[j])));
    }
  }
  EXPECT_LT(worst, 1e-5);
}

// A step change of every target: q, qd and qdd are continuous at the start and at the end of
// the transition (jumps over ±δ shrink like δ), whereas an abrupt parameter switch would make
// q itself jump by the amplitude change.
TEST(Gait, StaysC2WhenParametersChange) {
  const double t1 = 0.3137, Tb = 0.25;
  fb::Gait g(fig6(), {}, Tb);
  const fb::GaitParams tgt{12 * kDegToRad, 6 * kDegToRad, 40 * kDegToRad, 10 * kDegToRad, 5.0};
  g.set_target(t1, tgt);
  for (double te : {t1, t1 + Tb}) {
    for (double delta : {1e-4, 1e-5}) {
      const fb::WingMotion a = g.motion(te - delta), b = g.motion(te + delta);
      for (int j = 0; j < fb::kWingJoints; ++j) {
        // Jumps over 2δ for a C² function: |Δq| <= 2δ max|q̇| (~2δ·40), |Δq̇| <= 2δ max|q̈|
        // (~2δ·2000), |Δq̈| <= 2δ max|q⃛| (~2δ·1e5). Bounds with margin 2.
        EXPECT_LT(std::abs(b.q[j] - a.q[j]), 2 * delta * 80) << j;
        EXPECT_LT(std::abs(b.qd[j] - a.qd[j]), 2 * delta * 4000) << j;
        EXPECT_LT(std::abs(b.qdd[j] - a.qdd[j]), 2 * delta * 2e5) << j;
      }
    }
  }
  // After the transition the effective parameters are exactly the target.
  const fb::GaitParams p = g.params(t1 + Tb + 0.01);
  EXPECT_NEAR(p.A_sX, tgt.A_sX, 1e-15);
  EXPECT_NEAR(p.q0_sY, tgt.q0_sY, 1e-15);
  EXPECT_NEAR(p.f, tgt.f, 1e-14);
  // Before it, the old ones.
  EXPECT_NEAR(g.params(t1 - 1e-9).A_sX, fig6().A_sX, 1e-15);
}

TEST(Gait, PhaseIsIntegralOfFrequency) {
  const double Tb = 0.2;
  fb::Gait g(fig6(), {}, Tb);
  g.set_target(0.5, {5 * kDegToRad, 2 * kDegToRad, 60 * kDegToRad, 30 * kDegToRad, 6.0});
  double phi, phid, phidd;
  // Simpson integral of ω over [0, t] against φ(t).
  const int n = 2000;
  const double t = 0.9;
  double integral = 0;
  for (int i = 0; i <= n; ++i) {
    g.phase(t * i / n, phi, phid, phidd);
    const double wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    integral += wgt * phid;
  }
  integral *= t / (3.0 * n);
  g.phase(t, phi, phid, phidd);
  // Simpson error ~ t h⁴ max|ω''''| / 180 with h = 4.5e-4: < 1e-10 rad.
  EXPECT_NEAR(phi, integral, 1e-9);
  EXPECT_NEAR(phid, 2 * kPi * 6.0, 1e-12);  // after the transition
}

TEST(Gait, MergedTransitionsKeepTheSameTrajectory) {
  // Targets set long apart (transitions merged into the base) against the same schedule with
  // the last call checked before any merge: identical motion afterwards.
  fb::Gait a(fig6(), {}, 0.1), b(fig6(), {}, 0.1);
  const fb::GaitParams p1{7 * kDegToRad, 3 * kDegToRad, 55 * kDegToRad, 28 * kDegToRad, 4.2};
  const fb::GaitParams p2{6 * kDegToRad, 2 * kDegToRad, 58 * kDegToRad, 31 * kDegToRad, 4.1};
  a.set_target(0.2, p1);
  b.set_target(0.2, p1);
  a.set_target(0.5, p2);  // merges the first transition
  b.set_target(0.5, p2);
  a.set_target(1.0, p2);  // merges the second (no new change)
  EXPECT_GE(a.valid_from(), 0.6 - 1e-12);
  for (double t = 1.0; t < 1.5; t += 0.05) {
    const fb::WingMotion ma = a.motion(t), mb = b.motion(t);
    for (int j = 0; j < fb::kWingJoints; ++j) EXPECT_NEAR(ma.q[j], mb.q[j], 1e-12);
  }
  EXPECT_THROW(a.motion(0.3), std::invalid_argument);
}
