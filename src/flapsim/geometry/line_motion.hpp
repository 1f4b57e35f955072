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
#include "flapsim/geometry/wing_contour.hpp"

namespace flapsim::geometry {

struct PointMotion {
  Vec3 velocity;          // m/s, of LinePoint::position
  Vec3 angular_velocity;  // rad/s, of the section frame
};

/// One entry per point of `current`. dt > 0 (s) is the time between the two lines.
std::vector<PointMotion> finite_difference_motion(const LiftingLine& previous,
                                                  const LiftingLine& current, double dt);

/// The wing's own motion under each section instead of the line point's: first-order
/// differences of the contour at the section's ends, at the same normalised arc lengths,
///   v_k = 3/4 (L_k - L_prev(a_k)) / dt + 1/4 (T_k - T_prev(b_k)) / dt,
/// L_prev, T_prev the previous contour's leading and trailing edges (the quarter point is
/// L + (T - L)/4, so this is the velocity of the contour's points under the quarter point).
/// Why (docs/geometry.md "Point velocities"): the line point also slides along the wing from step
/// to step (its sections are re-found every step), and finite_difference_motion counts that slide
/// as a velocity through the air: at the root closure, and when the extraction changes its tangent
/// baseline (lines of two baselines differ by up to 1 cm: a jump of 1 cm / dt, enough to blow
/// up a fine run). The contour is built from the skeleton alone, so its motion has no such jumps;
/// for a rigid motion of the wing both give its velocity to O(dt).
/// angular_velocity: that of the chord direction only, (c_prev x c) / dt.
std::vector<PointMotion> contour_motion(const WingContour& previous, const LiftingLine& current,
                                        double dt);

}  // namespace flapsim::geometry
