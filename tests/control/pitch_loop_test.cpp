// The pitch loop of figure 10 with the delays of the coupled run, on a one-degree-of-freedom
// model of the period-mean pitch (docs/control.md "Pitch"):
//   I_Y theta'' = S_M . (q(t) - q_eq) + S_M,q0sY theta + d + M_w sin(2 pi f t),
// theta acting like q0_sY (eq. 10), d a moment bias, M_w the wings' inertial pitching moment
// over the stroke. The loop reads the running mean of eq. 7 (PeriodAverage), allocates with
// S+ and the compensation of eq. 11 (LongitudinalController) and its gait targets blend in
// over the gait's blend time (bird::Gait, C²): the mean lags half a period, the blend half its
// length. With the default bird's Cm-free S (the free-flight kinds') these delays decide
// whether the paper's gains hold the pitch: they do for the bird-length body (I_Y = 0.03 kg m²)
// with updates after every step and a quarter-period blend, not with updates after each period
// and a whole-period blend, and for no loop of this kind with the short water-density body
// (0.0041 kg m²), whose divergence (e-folding in 0.1 s) is faster than the mean's delay.
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/bird/gait.hpp"
#include "flapsim/control/longitudinal.hpp"
#include "flapsim/control/period_average.hpp"
#include "flapsim/core/types.hpp"

using flapsim::MatX;
using flapsim::VecX;
namespace fc = flapsim::control;
namespace fb = flapsim::bird;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The free-flight kinds' S (cases/flight.cpp: the default bird, lines without the section
// moment, h = 5 cm), per rad.
MatX flight_S() {
  MatX S(3, 4);
  S << -1.2927, -0.0089551, -0.065979, 0.29556,  //
      -0.12368, -0.046539, 0.06773, -0.012474,   //
      0.0066582, -0.015197, 0.031847, -0.062227;
  return S / kDeg;
}

struct PitchRun {
  double max_abs_mean_deg = 0;  ///< largest |theta_bar| after the first period
  double final_mean_deg = 0;    ///< theta_bar at the end
  bool lost = false;            ///< |theta| reached 90 deg
};

/// Flies the model for t_end_s with the loop after every step (every_step) or after each
/// period, the gait blending over blend_s; I in kg m², bias in N m.
PitchRun fly(double I, bool every_step, double blend_s, double bias_Nm, double t_end_s = 30.0) {
  const double f = 4.0, T = 1.0 / f, dt = T / 75;  // the default run's 75 steps per period
  const double M_wings = 0.45;  // N m, the held body's hold torque amplitude (docs/control.md)
  const MatX S = flight_S();
  VecX q_eq(4);
  q_eq << 4.15 * kDeg, 4 * kDeg, 28.1 * kDeg, 38.4 * kDeg;
  const fc::LongitudinalModel model = fc::longitudinal_model(S, q_eq, 1.2, I, 0.8, 1.3);
  fc::LongitudinalController ctl(model);
  fb::GaitParams g0{q_eq[0], q_eq[1], q_eq[2], q_eq[3], f};
  fb::Gait gait(g0, {}, blend_s);
  fc::PeriodAverage mean(T);
  // Released on the periodic motion the wings' moment drives (theta = -M_w/(I w^2) sin w t):
  // from rest the body would keep the mean rate M_w/(I w) (the run's soft release removes it).
  const double w = 2 * kPi * f;
  double th = 0, om = -M_wings / (I * w);
  PitchRun r;
  VecX sample(1);
  sample[0] = 0;
  mean.push(0.0, sample);
  const long n = std::lround(t_end_s / dt);
  for (long k = 0; k < n; ++k) {
    const double t = k * dt;
    const fb::GaitParams p = gait.params(t);
    VecX dq(4);
    dq << p.q0_sY - q_eq[0] + th, p.A_sY - q_eq[1], p.A_sX - q_eq[2], p.q0_sZ - q_eq[3];
    const double M = S.row(2).dot(dq) + bias_Nm + M_wings * std::sin(2 * kPi * f * t);
    om += M / I * dt;  // semi-implicit Euler: the run's steps are this short
    th += om * dt;
    sample[0] = th;
    mean.push(t + dt, sample);
    if (std::abs(th) >= kPi / 2) {
      r.lost = true;
      return r;
    }
    const bool update = every_step ? mean.full() : (k + 1) % 75 == 0;
    if (!update) continue;
    const double th_bar = mean.mean()[0];
    const VecX q = ctl.update({}, {0, 0, th_bar}, every_step ? dt : T);
    gait.set_target(t + dt, {q[0], q[1], q[2], q[3], f});
    if (t > T) r.max_abs_mean_deg = std::max(r.max_abs_mean_deg, std::abs(th_bar) / kDeg);
    r.final_mean_deg = th_bar / kDeg;
  }
  return r;
}

}  // namespace

// A bias of 0.01 N m is the fixed-body equilibrium's tolerance on M_Y (ibis-equilibrium).
TEST(PitchLoop, HoldsTheBirdLengthBodyWithEveryStepUpdatesAndAShortBlend) {
  const PitchRun r = fly(0.03, true, 0.0625, 0.01);
  ASSERT_FALSE(r.lost);
  // The integrator removes the bias: after 30 s (39 pitch time constants 1/a) what is left is
  // the slowest pole's tail. 0.05 deg is a tenth of the trim check's drift tolerance.
  EXPECT_LT(std::abs(r.final_mean_deg), 0.05);
  // The excursion: without delays the loop's triple pole -a answers the bias step with
  // theta = (d/I) t^2 e^(-a t) / 2, whose peak is (d/I) 2 e^-2 / a^2 (3.1 deg here). The
  // delays make the response oscillate (about 2.5 s, as in the coupled run) and overshoot: at
  // most twice that peak.
  const double a = 1.3, ideal_peak_deg = 0.01 / 0.03 * 2 * std::exp(-2.0) / (a * a) / kDeg;
  EXPECT_LT(r.max_abs_mean_deg, 2 * ideal_peak_deg);
}

TEST(PitchLoop, LosesTheBirdLengthBodyWithPeriodUpdatesAndAWholePeriodBlend) {
  EXPECT_TRUE(fly(0.03, false, 0.25, 0.01).lost);
}

TEST(PitchLoop, LosesTheShortBodyWhateverTheUpdate) {
  EXPECT_TRUE(fly(0.0041, true, 0.0625, 0.01).lost);
  EXPECT_TRUE(fly(0.0041, false, 0.25, 0.01).lost);
}
