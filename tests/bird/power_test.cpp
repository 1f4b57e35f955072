// Period average (eq. 7) and joint power bookkeeping.
#include "flapsim/bird/power.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace fb = flapsim::bird;
using flapsim::kPi;

// The trapezoidal rule over a whole period of a trigonometric polynomial of degree < N (N
// samples per period) is exact: round-off only.
TEST(PeriodAverage, ExactForTrigonometricPolynomials) {
  const double T = 0.25;
  fb::PeriodAverage avg(T);
  const int N = 100;
  for (int i = 0; i <= 3 * N; ++i) {
    const double t = i * T / N, w = 2 * kPi / T;
    avg.add(t, 2.0 + std::sin(w * t) + 3 * std::pow(std::cos(w * t), 2) - std::sin(5 * w * t));
    if (i < N) {
      EXPECT_FALSE(avg.full());
    }
  }
  ASSERT_TRUE(avg.full());
  EXPECT_NEAR(avg.mean(), 2.0 + 1.5, 1e-12);
}

TEST(PeriodAverage, CutsTheOldestIntervalWhenTheWindowIsNotAligned) {
  fb::PeriodAverage avg(1.0);
  // f(t) = t sampled every 0.3: mean over [t_end − 1, t_end] of a linear function is exact.
  for (int i = 0; i <= 10; ++i) avg.add(0.3 * i, 0.3 * i);
  EXPECT_NEAR(avg.mean(), 3.0 - 0.5, 1e-12);
}
