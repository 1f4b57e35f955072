#include "flapsim/geometry/force_transfer.hpp"

#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/geometry/polyline.hpp"

namespace flapsim::geometry {

int nearest_feather(std::span<const FeatherSegment> feathers, const Vec3& x) {
  FLAPSIM_CHECK(!feathers.empty(), "nearest_feather needs at least one feather");
  int best = 0;
  double best_d = nearest_on_segment(x, feathers[0].root, feathers[0].tip).distance;
  for (std::size_t f = 1; f < feathers.size(); ++f) {
    const double dist = nearest_on_segment(x, feathers[f].root, feathers[f].tip).distance;
    if (dist < best_d) {
      best_d = dist;
      best = static_cast<int>(f);
    }
  }
  return best;
}

std::vector<FeatherLoad> transfer_line_forces(std::span<const FeatherSegment> feathers,
                                              std::span<const Vec3> points,
                                              std::span<const Vec3> forces,
                                              std::span<const Vec3> moments,
                                              std::vector<int>* assignment) {
  FLAPSIM_CHECK(points.size() == forces.size(),
                "transfer_line_forces: " + std::to_string(points.size()) + " points but " +
                    std::to_string(forces.size()) + " forces");
  FLAPSIM_CHECK(moments.empty() || moments.size() == points.size(),
                "transfer_line_forces: moments must be empty or one per point");
  std::vector<FeatherLoad> loads(feathers.size());
  if (assignment) assignment->assign(points.size(), -1);
  for (std::size_t l = 0; l < points.size(); ++l) {
    const int f = nearest_feather(feathers, points[l]);
    if (assignment) (*assignment)[l] = f;
    loads[f].force += forces[l];
    loads[f].moment += (points[l] - feathers[f].centre()).cross(forces[l]);
    if (!moments.empty()) loads[f].moment += moments[l];
  }
  return loads;
}

}  // namespace flapsim::geometry
