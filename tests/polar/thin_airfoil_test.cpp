// The analytic thin-airfoil polar: C_L = 2 pi (alpha - alpha0), constant C_D and C_M.
#include "flapsim/polar/thin_airfoil.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "flapsim/core/types.hpp"

namespace flapsim::polar {
namespace {

TEST(ThinAirfoilPolar, IsTwoPiAlphaMinusAlpha0) {
  ThinAirfoil p;
  p.alpha0 = -2 * kDegToRad;
  p.cd0 = 0.01;
  p.cm0 = -0.05;
  const ThinAirfoilPolar polar(p);
  for (double a_deg : {-8.0, -2.0, 0.0, 3.0, 10.0}) {
    const Coefficients c = polar.at(a_deg * kDegToRad, 1e5);
    EXPECT_NEAR(c.cl, 2 * kPi * (a_deg + 2) * kDegToRad, 1e-14);
    EXPECT_EQ(c.cd, 0.01);
    EXPECT_EQ(c.cm, -0.05);
    EXPECT_FALSE(c.alpha_extended);
  }
  EXPECT_EQ(polar.usage().lookups, 5);
  EXPECT_EQ(polar.usage().extended(), 0);
}

TEST(ThinAirfoilPolar, CountsLookupsBeyondValidity) {
  const ThinAirfoilPolar polar;  // valid to +-15 deg
  EXPECT_TRUE(polar.at(20 * kDegToRad, 1e5).alpha_extended);
  EXPECT_TRUE(polar.at(-16 * kDegToRad, 1e5).alpha_extended);
  EXPECT_FALSE(polar.at(14 * kDegToRad, 1e5).alpha_extended);
  EXPECT_EQ(polar.usage().alpha_above, 1);
  EXPECT_EQ(polar.usage().alpha_below, 1);
  // Angles are wrapped: 2 pi + 5 deg is 5 deg.
  EXPECT_NEAR(polar.at(2 * kPi + 5 * kDegToRad, 1e5).cl, 2 * kPi * 5 * kDegToRad, 1e-12);
}

}  // namespace
}  // namespace flapsim::polar
