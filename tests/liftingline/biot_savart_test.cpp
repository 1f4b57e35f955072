// Regularised Biot-Savart kernels against the singular (exact) formulas far from the core and
// the 2-D core profile near a long segment.
#include "flapsim/liftingline/biot_savart.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace flapsim::liftingline {
namespace {

// Exact velocity of a straight segment of unit circulation (Katz & Plotkin eq. 10.115).
Vec3 exact_segment(const Vec3& a, const Vec3& b, const Vec3& x) {
  const Vec3 r1 = x - a, r2 = x - b, r0 = b - a;
  const Vec3 c = r1.cross(r2);
  return c / (4 * kPi * c.squaredNorm()) * r0.dot(r1 / r1.norm() - r2 / r2.norm());
}

TEST(SegmentVelocity, MatchesExactFarFromCore) {
  const Vec3 a(0, 0, 0), b(0.3, 1, 0.1);
  const double delta = 1e-3;
  for (const Vec3& x : {Vec3(1, 0.5, 0.2), Vec3(-0.5, 2, 1), Vec3(0.2, 0.5, -0.7)}) {
    const Vec3 u = segment_velocity(a, b, x, delta), ue = exact_segment(a, b, x);
    // Regularisation changes the result by O((delta/d)^2) ~ 1e-5 here.
    EXPECT_LT((u - ue).norm(), 1e-4 * ue.norm());
  }
}

TEST(SegmentVelocity, HasTwoDimensionalCoreProfile) {
  // Near the middle of a long segment: C d / (2 pi (d^2 + delta^2)), also inside the core.
  const double delta = 0.05, L = 1000;
  for (double d : {0.01, 0.05, 0.2}) {
    const Vec3 u = segment_velocity(Vec3(0, -L, 0), Vec3(0, L, 0), Vec3(d, 0, 0), delta);
    const double ref = d / (2 * kPi * (d * d + delta * delta));
    EXPECT_NEAR(u.z(), -ref, 1e-6 * ref) << d;  // sense: y-axis vortex, point at +x: -z
    EXPECT_NEAR(u.x(), 0.0, 1e-12);
  }
  EXPECT_EQ(segment_velocity(Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(0, 3, 0), delta).norm(), 0.0);
}

TEST(ParticleVelocity, MatchesSingularFarField) {
  const Vec3 xp(0.1, 0.2, 0.3), alpha(0.01, -0.02, 0.03), x(1.5, -1, 2);
  const Vec3 r = x - xp;
  const Vec3 ue = -r.cross(alpha) / (4 * kPi * std::pow(r.norm(), 3));
  // High-order algebraic kernel: error O((sigma/r)^4) ~ 1e-8 at sigma/r ~ 0.01.
  EXPECT_LT((particle_velocity(xp, alpha, x, 0.025) - ue).norm(), 1e-6 * ue.norm());
}

}  // namespace
}  // namespace flapsim::liftingline
