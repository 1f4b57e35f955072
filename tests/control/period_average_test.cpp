// Eq. 7 against closed-form means.
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/control/period_average.hpp"

using flapsim::VecX;
using flapsim::control::PeriodAverage;

namespace {
VecX v1(double x) { return VecX::Constant(1, x); }
}  // namespace

TEST(PeriodAverage, LinearSignalIsAveragedExactly) {
  // f = 3 t - 1 over [t - T, t] has mean 3 (t - T/2) - 1; trapezoid + linear interpolation of
  // the window start are exact for a linear f: round-off tolerance.
  const double T = 0.25, dt = T / 7.3;  // window start falls between samples
  PeriodAverage avg(T);
  double t = 0;
  for (int i = 0; i < 40; ++i, t += dt) avg.push(t, v1(3 * t - 1));
  t -= dt;
  ASSERT_TRUE(avg.full());
  EXPECT_NEAR(avg.mean()[0], 3 * (t - T / 2) - 1, 1e-12);
}

TEST(PeriodAverage, PeriodicSignalGivesItsMeanOverAWholePeriod) {
  // c + A sin(w t + phi) sampled uniformly over a whole period: the trapezoid rule is exact for
  // trigonometric polynomials of degree < number of samples, so the mean is c to round-off.
  const double T = 0.25, w = 2 * M_PI / T;
  PeriodAverage avg(T);
  const int n = 75;
  for (int i = 0; i <= 3 * n; ++i) {
    const double t = i * T / n;
    avg.push(t, v1(2.5 + 7 * std::sin(w * t + 0.3) + std::cos(2 * w * t)));
  }
  EXPECT_NEAR(avg.mean()[0], 2.5, 1e-12);
}

TEST(PeriodAverage, UnalignedWindowErrorIsSecondOrderInTheStep) {
  // Window start between samples: the error of composite trapezoid + interpolation is bounded
  // by (dt^2/12 + dt^2/8) max|f''| = (5/24) dt^2 A w^2 for f = A sin(w t); checked at two dt
  // against that bound (no tuning: the bound is the textbook one).
  const double T = 1.0, w = 2 * M_PI / T, A = 1.0;
  for (double dt : {T / 20.7, T / 41.3}) {
    PeriodAverage avg(T);
    double t = 0;
    for (; t < 2.37; t += dt) avg.push(t, v1(A * std::sin(w * t)));
    const double t_end = t - dt;
    const double exact = (std::cos(w * (t_end - T)) - std::cos(w * t_end)) / (w * T) * A;
    EXPECT_LE(std::abs(avg.mean()[0] - exact), 5.0 / 24 * dt * dt * A * w * w) << dt;
  }
}

TEST(PeriodAverage, NotFullBeforeAPeriodAndRejectsTimeGoingBack) {
  PeriodAverage avg(1.0);
  avg.push(0.0, v1(1));
  avg.push(0.5, v1(3));
  EXPECT_FALSE(avg.full());
  EXPECT_NEAR(avg.mean()[0], 2.0, 1e-15);  // mean over what there is
  EXPECT_THROW(avg.push(0.5, v1(1)), std::invalid_argument);
  EXPECT_THROW(PeriodAverage(0.0), std::invalid_argument);
}

TEST(PeriodAverage, HeldValuesAreIntegratedExactly) {
  // A piecewise-constant signal (a load held over each step): the mean over the last period is
  // the sum of value x overlap with the window, exact but for round-off; a window start inside
  // an interval counts only its part.
  const double T = 1.0, dt = 0.3;
  PeriodAverage avg(T);
  double t = 0;
  for (int i = 0; i < 5; ++i, t += dt) avg.push_held(t, t + dt, v1(i));
  // Intervals [0,.3]:0 [.3,.6]:1 [.6,.9]:2 [.9,1.2]:3 [1.2,1.5]:4; window [0.5, 1.5].
  ASSERT_TRUE(avg.full());
  EXPECT_NEAR(avg.mean()[0], (0.1 * 1 + 0.3 * 2 + 0.3 * 3 + 0.3 * 4) / 1.0, 1e-12);
}

TEST(PeriodAverage, HeldValuesBeforeAFullPeriodAverageWhatIsCovered) {
  PeriodAverage avg(1.0);
  avg.push_held(0.2, 0.4, v1(1));
  avg.push_held(0.4, 0.5, v1(4));
  EXPECT_FALSE(avg.full());
  EXPECT_NEAR(avg.mean()[0], (0.2 * 1 + 0.1 * 4) / 0.3, 1e-12);
  EXPECT_ANY_THROW(avg.push_held(0.6, 0.7, v1(0)));  // a gap
  EXPECT_ANY_THROW(avg.push(0.8, v1(0)));            // the other form
}
