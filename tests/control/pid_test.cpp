// PI/PID pole placement (eq. 12-16) against the closed-form critically damped responses.
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/control/pid.hpp"

namespace fc = flapsim::control;

TEST(Pid, GainsAreThePapersPolePlacement) {
  // Section 4.3 with the ibis (m = 1.2 kg) and a = 0.8 1/s: kP = 2 a m, kI = a^2 m.
  const auto pi = fc::pi_critical_gains(0.8, 1.2);
  EXPECT_DOUBLE_EQ(pi.kp, 1.92);
  EXPECT_DOUBLE_EQ(pi.ki, 0.768);
  EXPECT_DOUBLE_EQ(pi.kd, 0.0);
  const auto pid = fc::pid_critical_gains(1.3, 0.01);
  EXPECT_DOUBLE_EQ(pid.kd, 3 * 1.3 * 0.01);
  EXPECT_DOUBLE_EQ(pid.kp, 3 * 1.3 * 1.3 * 0.01);
  EXPECT_DOUBLE_EQ(pid.ki, 1.3 * 1.3 * 1.3 * 0.01);
  EXPECT_THROW(fc::pi_critical_gains(0.0, 1.2), std::invalid_argument);
}

// Closed loops simulated with a zero-order hold of the controller output at step dt and exact
// integration of the plant over each step. The continuous responses to a unit step:
//   PI on v' = F/m  (eq. 12):   v(t) = 1 - e^{-at} (1 - a t)
//   PID on th'' = M/I (eq. 13): th(t) = 1 - e^{-at} (1 - 2 a t + a^2 t^2 / 2)
// (partial fractions of (2as + a^2)/(s (s+a)^2) and (3as^2 + 3a^2 s + a^3)/(s (s+a)^3)).
// The discrete loop differs by the hold (a delay of dt/2) and the backward-difference kick:
// errors O(a dt); with a dt = 1e-4 the tolerance 2e-3 leaves a factor of ~10.
TEST(Pid, PiVelocityLoopIsCriticallyDamped) {
  const double a = 0.8, m = 1.2, dt = 1.25e-4;
  fc::Pid pi(fc::pi_critical_gains(a, m));
  double v = 0, max_err = 0;
  pi.update(0.0, dt);  // at rest before the step
  for (int k = 0; k * dt < 8.0; ++k) {
    const double F = pi.update(1.0 - v, dt);
    v += F / m * dt;
    const double t = (k + 1) * dt;
    max_err = std::max(max_err, std::abs(v - (1 - std::exp(-a * t) * (1 - a * t))));
  }
  EXPECT_LT(max_err, 2e-3);
}

TEST(Pid, PidPitchLoopIsCriticallyDamped) {
  const double a = 1.3, I = 0.02, dt = 1e-4;
  fc::Pid pid(fc::pid_critical_gains(a, I));
  double th = 0, om = 0, max_err = 0;
  pid.update(0.0, dt);
  for (int k = 0; k * dt < 8.0; ++k) {
    const double M = pid.update(1.0 - th, dt);
    th += om * dt + 0.5 * M / I * dt * dt;
    om += M / I * dt;
    const double t = (k + 1) * dt;
    const double ref = 1 - std::exp(-a * t) * (1 - 2 * a * t + 0.5 * a * a * t * t);
    max_err = std::max(max_err, std::abs(th - ref));
  }
  EXPECT_LT(max_err, 2e-3);
}

// The damped plant m v' = F - c v: the closed loop's slow pole is -a for every c, and with
// c = 0 the gains are eq. 15's. Simulated like the loops above: the unit step's error e(t)
// must decay like the slowest pole: e(t) e^{a t} stays within 1 + a t (the double pole without
// a zero, c = 2 a m, reaches it: e = e^{-at}(1 + a t)); 10 % margin for the discrete hold. A
// slower pole 0.9 a would exceed it by e^{0.1 a t} = 1.9 at t = 8 s.
TEST(Pid, DampedPiKeepsTheSlowPoleAtA) {
  const double a = 0.8, m = 1.2, dt = 1e-4;
  const auto g0 = fc::pi_damped_gains(a, m, 0.0), gc = fc::pi_critical_gains(a, m);
  EXPECT_DOUBLE_EQ(g0.kp, gc.kp);
  EXPECT_DOUBLE_EQ(g0.ki, gc.ki);
  for (const double c : {0.5, 2 * a * m, 4.5, 10.0}) {
    const auto g = fc::pi_damped_gains(a, m, c);
    EXPECT_GE(g.kp, 0.0);
    // roots of m s^2 + (c + kP) s + kI: the slower one is -a
    const double B = (c + g.kp) / m, C = g.ki / m, disc = std::max(B * B - 4 * C, 0.0);
    EXPECT_NEAR(0.5 * (B - std::sqrt(disc)), a, 1e-6 * a) << "c = " << c;
    fc::Pid pi(g);
    double v = 0, worst = 0;
    pi.update(0.0, dt);
    for (int k = 0; k * dt < 8.0; ++k) {
      v += (pi.update(1.0 - v, dt) - c * v) / m * dt;
      worst = std::max(worst, std::abs(1.0 - v) * std::exp(a * (k + 1) * dt));
    }
    EXPECT_LT(worst, 1.1 * (1 + a * 8.0)) << "c = " << c;
  }
  EXPECT_THROW(fc::pi_damped_gains(a, m, -1.0), std::invalid_argument);
}

TEST(Pid, IntegralRemovesAConstantDisturbance) {
  // v' = (F + d)/m with d = -0.5 N (a linearisation error): the PI's integral drives the
  // steady-state error to zero (the reason section 4.3 gives for it). After 20/a the
  // transient e^{-at}(1 + ...) is below 1e-6 of the disturbance scale.
  const double a = 0.8, m = 1.2, dt = 1e-3, d = -0.5;
  fc::Pid pi(fc::pi_critical_gains(a, m));
  double v = 0;
  for (int k = 0; k * dt < 25 / a; ++k) v += (pi.update(0.3 - v, dt) + d) / m * dt;
  EXPECT_NEAR(v, 0.3, 1e-5);
  EXPECT_NEAR(pi.output(), -d, 1e-4);
}
