#include "flapsim/geometry/polyline.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace flapsim::geometry {
namespace {

// Exact arithmetic on short decimal lengths: tolerances are round-off (1e-15 m on O(1) m).
constexpr double kRound = 1e-14;

Polyline l_shape() { return make_polyline({Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(3, 1, 0)}); }

TEST(Polyline, ArcLengthIsCumulative) {
  const Polyline p = l_shape();
  ASSERT_EQ(p.arc.size(), 3u);
  EXPECT_DOUBLE_EQ(p.arc[1], 3.0);
  EXPECT_DOUBLE_EQ(p.length(), 4.0);
}

TEST(Polyline, PointAtNormalisedArcLength) {
  const Polyline p = l_shape();
  EXPECT_LT((point_at(p, 0.0) - Vec3(0, 0, 0)).norm(), kRound);
  EXPECT_LT((point_at(p, 0.5) - Vec3(2, 0, 0)).norm(), kRound);
  EXPECT_LT((point_at(p, 0.75) - Vec3(3, 0, 0)).norm(), kRound);
  EXPECT_LT((point_at(p, 0.875) - Vec3(3, 0.5, 0)).norm(), kRound);
  EXPECT_LT((point_at(p, 1.0) - Vec3(3, 1, 0)).norm(), kRound);
}

TEST(Polyline, ExtendsEndSegmentsLinearly) {
  const Polyline p = l_shape();
  EXPECT_LT((point_at(p, -0.25) - Vec3(-1, 0, 0)).norm(), kRound);
  EXPECT_LT((point_at(p, 1.25) - Vec3(3, 2, 0)).norm(), kRound);
}

TEST(Polyline, TangentOfHoldingSegment) {
  const Polyline p = l_shape();
  EXPECT_LT((tangent_at(p, 0.3) - Vec3(1, 0, 0)).norm(), kRound);
  EXPECT_LT((tangent_at(p, 0.75) - Vec3(0, 1, 0)).norm(), kRound);  // vertex: segment after it
  EXPECT_LT((tangent_at(p, 0.9) - Vec3(0, 1, 0)).norm(), kRound);
}

TEST(Polyline, SamplesAreEvenlySpacedInArcLength) {
  const Polyline p = l_shape();
  const auto s = sample(p, 9);
  ASSERT_EQ(s.size(), 9u);
  EXPECT_LT((s[4] - Vec3(2, 0, 0)).norm(), kRound);
  EXPECT_LT((s[7] - Vec3(3, 0.5, 0)).norm(), kRound);
  EXPECT_LT((s.back() - Vec3(3, 1, 0)).norm(), kRound);
}

TEST(Polyline, NearestPoint) {
  const Polyline p = l_shape();
  const PolylinePoint q = nearest_point(p, Vec3(4, 0.5, 1));
  EXPECT_LT((q.point - Vec3(3, 0.5, 0)).norm(), kRound);
  EXPECT_NEAR(q.sigma, 0.875, kRound);
  EXPECT_NEAR(q.distance, std::sqrt(2.0), kRound);
}

TEST(Polyline, RejectsRepeatedVertexAndTooFewPoints) {
  EXPECT_THROW(make_polyline({Vec3(0, 0, 0)}), std::invalid_argument);
  EXPECT_THROW(make_polyline({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0)}), std::invalid_argument);
}

}  // namespace
}  // namespace flapsim::geometry
