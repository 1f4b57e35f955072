#include "flapsim/geometry/wing_contour.hpp"

#include "flapsim/core/error.hpp"

namespace flapsim::geometry {

Vec3 trailing_root_point(const WingPoints& wing) {
  FLAPSIM_CHECK(!wing.feather_tips.empty(), "wing contour needs feather tips");
  FLAPSIM_CHECK(wing.body_forward.norm() > 0.0, "wing contour needs the body's forward axis");
  const Vec3 x_b = wing.body_forward.normalized();
  return wing.shoulder + (wing.feather_tips.front() - wing.shoulder).dot(x_b) * x_b;
}

WingContour build_wing_contour(const WingPoints& wing) {
  FLAPSIM_CHECK(wing.feather_tips.size() >= 2,
                "wing contour needs at least 2 feather tips (innermost to outermost)");
  const Vec3 root = trailing_root_point(wing);
  FLAPSIM_CHECK((wing.feather_tips.front() - wing.shoulder).dot(wing.body_forward) < 0.0,
                "wing contour: the innermost feather tip must be behind the shoulder");
  std::vector<Vec3> te;
  te.reserve(wing.feather_tips.size() + 1);
  te.push_back(root);
  te.insert(te.end(), wing.feather_tips.begin(), wing.feather_tips.end());
  const Vec3& tip = wing.feather_tips.back();
  return {make_polyline({wing.shoulder, wing.wrist, wing.hand_tip, tip}), make_polyline(te)};
}

}  // namespace flapsim::geometry
