#include "flapsim/geometry/force_transfer.hpp"

#include <gtest/gtest.h>

#include <random>

#include "flapsim/geometry/lifting_line.hpp"
#include "synthetic_wing.hpp"

namespace flapsim::geometry {
namespace {

TEST(ForceTransfer, NearestFeatherIsBySegmentDistance) {
  // A long feather (root at the origin, 1 m along +X) and a short one whose centre is nearer to
  // the test point than the long feather's centre: the point sits beside the long feather's root.
  const std::vector<FeatherSegment> f = {{Vec3(0, 0, 0), Vec3(1, 0, 0)},
                                         {Vec3(0, 0.3, 0), Vec3(0.1, 0.3, 0)}};
  const Vec3 x(0.05, 0.1, 0);
  EXPECT_LT((x - f[1].centre()).norm(), (x - f[0].centre()).norm());
  EXPECT_EQ(nearest_feather(f, x), 0);
}

TEST(ForceTransfer, PreservesTotalForceAndMomentAboutAnyPoint) {
  const testing::SyntheticWing w = testing::make_wing(testing::period_pose(2, 12));
  ExtractionOptions opt;
  opt.n_points = 60;
  const LiftingLine line = extract_lifting_line(build_wing_contour(w.points), opt);
  std::mt19937 gen(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> x, df, dm;
  for (const LinePoint& p : line.points) {
    x.push_back(p.position);
    df.push_back(Vec3(g(gen), g(gen), g(gen)));
    dm.push_back(0.01 * Vec3(g(gen), g(gen), g(gen)));
  }
  std::vector<int> assignment;
  const std::vector<FeatherLoad> loads = transfer_line_forces(w.feathers, x, df, dm, &assignment);
  // Every feather gets some points on this wing (the line spans all seven).
  std::vector<int> count(w.feathers.size(), 0);
  for (int a : assignment) ++count[a];
  for (int c : count) EXPECT_GT(c, 0);

  for (const Vec3& o : {Vec3(0, 0, 0), Vec3(0.3, -0.2, 0.5), Vec3(-10, 4, 2)}) {
    Vec3 f_line = Vec3::Zero(), m_line = Vec3::Zero(), f_fea = Vec3::Zero(), m_fea = Vec3::Zero();
    for (std::size_t l = 0; l < x.size(); ++l) {
      f_line += df[l];
      m_line += (x[l] - o).cross(df[l]) + dm[l];
    }
    for (std::size_t f = 0; f < loads.size(); ++f) {
      f_fea += loads[f].force;
      m_fea += (w.feathers[f].centre() - o).cross(loads[f].force) + loads[f].moment;
    }
    // Round-off: 60 terms of O(1) N and lever arms up to |o| ~ 11 m, about 1e-16 * 60 * 11 each;
    // 1e-12 leaves a factor of ~10 for summation order.
    const double scale = 1.0 + (x.front() - o).norm();
    EXPECT_LT((f_line - f_fea).norm(), 1e-13 * x.size());
    EXPECT_LT((m_line - m_fea).norm(), 1e-13 * x.size() * scale);
  }
}

TEST(ForceTransfer, RejectsMismatchedSizes) {
  const std::vector<FeatherSegment> f = {{Vec3(0, 0, 0), Vec3(1, 0, 0)}};
  const std::vector<Vec3> x = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  const std::vector<Vec3> df = {Vec3(0, 0, 1)};
  EXPECT_THROW(transfer_line_forces(f, x, df), std::invalid_argument);
}

}  // namespace
}  // namespace flapsim::geometry
