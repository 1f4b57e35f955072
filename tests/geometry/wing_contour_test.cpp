#include "flapsim/geometry/wing_contour.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "synthetic_wing.hpp"

namespace flapsim::geometry {
namespace {

TEST(WingContour, LeadingEdgeRunsShoulderWristHandTip) {
  const testing::SyntheticWing w = testing::make_wing(testing::period_pose(3, 12));
  const WingContour c = build_wing_contour(w.points);
  ASSERT_EQ(c.leading_edge.points.size(), 4u);
  EXPECT_EQ(c.leading_edge.points[0], w.points.shoulder);
  EXPECT_EQ(c.leading_edge.points[1], w.points.wrist);
  EXPECT_EQ(c.leading_edge.points[2], w.points.hand_tip);
  EXPECT_EQ(c.leading_edge.points[3], w.points.feather_tips.back());
}

TEST(WingContour, TrailingEdgeJoinsFeatherTipsAndMeetsLeadingEdgeAtTip) {
  const testing::SyntheticWing w = testing::make_wing(testing::period_pose(0, 12));
  const WingContour c = build_wing_contour(w.points);
  ASSERT_EQ(c.trailing_edge.points.size(), 8u);
  for (std::size_t i = 0; i < 7; ++i)
    EXPECT_EQ(c.trailing_edge.points[i + 1], w.points.feather_tips[i]);
  EXPECT_EQ(c.trailing_edge.points.back(), c.leading_edge.points.back());
}

TEST(WingContour, TrailingEdgeStartsOnBodyAxisLevelWithInnermostFeatherTip) {
  const testing::SyntheticWing w = testing::make_wing(testing::period_pose(2, 12));
  const WingContour c = build_wing_contour(w.points);
  const Vec3 r = c.trailing_edge.points.front();
  const Vec3 s = w.points.shoulder, t4 = w.points.feather_tips.front();
  // On the body's forward axis through the shoulder (here X), level with the s4 tip in X.
  // Exact arithmetic up to round-off on O(0.1) m coordinates.
  EXPECT_NEAR(r.y(), s.y(), 1e-15);
  EXPECT_NEAR(r.z(), s.z(), 1e-15);
  EXPECT_NEAR(r.x(), t4.x(), 1e-15);
  EXPECT_LT(r.x(), s.x());
}

TEST(WingContour, RejectsFewerThanTwoFeathersOrTipAheadOfShoulder) {
  WingPoints p{
      Vec3(0, 0, 0), Vec3(0, 0.3, 0), Vec3(0, 0.4, 0), {Vec3(-0.1, 0.6, 0)}, Vec3::UnitX()};
  EXPECT_THROW(build_wing_contour(p), std::invalid_argument);
  p.feather_tips = {Vec3(0.1, 0.1, 0), Vec3(-0.1, 0.6, 0)};
  EXPECT_THROW(build_wing_contour(p), std::invalid_argument);
}

}  // namespace
}  // namespace flapsim::geometry
