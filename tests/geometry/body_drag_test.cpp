#include "flapsim/geometry/body_drag.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace flapsim::geometry {
namespace {

// The ibis values of paper section 3 (here as test inputs; the scenario supplies them).
const BodyDragParams kIbis{0.291, 9.19e-3};

TEST(BodyDrag, IbisAt15MetresPerSecondIs0369Newton) {
  // Paper section 3: U = 15 m/s (rho = 1.225 kg/m^3) gives D = 0.369 N. The paper gives three
  // significant digits, so the reference is 0.369 +- 0.0005 N.
  const Vec3 d = body_drag(kIbis, 1.225, Vec3(-15.0, 0.0, 0.0));
  EXPECT_NEAR(d.norm(), 0.369, 0.0005);
  // Along the relative air velocity: pure -X for a bird flying along +X.
  EXPECT_LT(d.x(), 0.0);
  EXPECT_EQ(d.y(), 0.0);
  EXPECT_EQ(d.z(), 0.0);
}

TEST(BodyDrag, AlongRelativeAirVelocityAndQuadraticInSpeed) {
  const Vec3 u(-14.0, 1.0, -2.0);
  const Vec3 d1 = body_drag(kIbis, 1.225, u);
  const Vec3 d2 = body_drag(kIbis, 1.225, 2.0 * u);
  // Parallel to u (round-off on O(1) quantities) and four times larger at twice the speed.
  EXPECT_NEAR(d1.normalized().dot(u.normalized()), 1.0, 1e-14);
  EXPECT_NEAR(d2.norm() / d1.norm(), 4.0, 1e-13);
  EXPECT_EQ(body_drag(kIbis, 1.225, Vec3::Zero()), Vec3::Zero());
}

}  // namespace
}  // namespace flapsim::geometry
