// Velocities of lifting-line points by first-order finite differences in time (paper appendix C:
// "computed with first order finite differences with the current position and the one of the
// previous time step").
//
// The line may have a different number of points at each step (appendix B), so points are
// matched by their distribution parameter u (lifting_line.hpp), not by index:
// - same distribution (same u_k at each index): point k is matched with point k. A rigid
//   translation or rotation of the wing then gives the exact mean velocity and angular velocity
//   over the step (up to the extraction tolerance).
// - otherwise: the previous line is interpolated linearly in u (frames: the interpolated vectors
//   are re-orthonormalised). This adds an interpolation error O(h^2 kappa)/dt (h spacing, kappa
//   curvature of the line) to the velocity. To avoid it when the point count changes,
//   re-extract the previous step's contour with the new distribution and difference that.
// Velocities in m/s, angular velocities in rad/s, in the frame of the lines (I in flapsim).
// The angular velocity is that of the section frame (chord_dir, line_dir, up_dir):
// omega = log(R_now R_prev^T) / dt.
#pragma once

#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/geometry/lifting_line.hpp"

namespace flapsim::geometry {

struct PointMotion {
  Vec3 velocity;          // m/s, of LinePoint::position
  Vec3 angular_velocity;  // rad/s, of the section frame
};

/// One entry per point of `current`. dt > 0 (s) is the time between the two lines.
std::vector<PointMotion> finite_difference_motion(const LiftingLine& previous,
                                                  const LiftingLine& current, double dt);

}  // namespace flapsim::geometry
