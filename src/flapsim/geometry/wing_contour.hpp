// Wing contour: leading and trailing edges of one wing from its skeleton points (paper section
// 2.3, figure 4).
//
// - Leading edge: straight from the shoulder to the wrist (the propatagial tendon), then along
//   the hand to the hand tip (the root of the outermost primary, p3) and along p3 to its tip,
//   which is the wing tip.
// - Trailing edge: the feather tips joined from the innermost (s4) to the outermost (p3); it
//   meets the leading edge at the wing tip (the p3 tip is the last point of both edges).
// - Root closure (our choice; the paper does not say): the wing meets the body side along its
//   longitudinal axis. The trailing edge starts at the trailing root point R_T = S + ((T_s4 - S)
//   . x_B) x_B, the point on the body axis through the shoulder S level with the s4 tip T_s4
//   (x_B: the body's unit forward axis), and runs straight to T_s4 and on through the feather
//   tips. The root chord S -> R_T is thus along -x_B, orthogonal to a line leaving the body
//   sideways, so the lifting line starts at the body side and the wing between the shoulder and
//   the innermost feather (the propatagium and the covert feathers over the arm, figure 4) lifts.
//   Nothing inboard of the shoulder lifts (the model is body-less, paper section 5.1).
// Points in m, in any one frame (frame I in flapsim), for the right or the left wing alike.
#pragma once

#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/geometry/polyline.hpp"

namespace flapsim::geometry {

/// Skeleton points of one wing, as the bird module computes them from the multibody state.
struct WingPoints {
  Vec3 shoulder;                   // m
  Vec3 wrist;                      // m
  Vec3 hand_tip;                   // end of the hand segment = root of p3, m
  std::vector<Vec3> feather_tips;  // >= 2, innermost (s4) first, outermost (p3, wing tip) last
  Vec3 body_forward;               // x_B, the body's forward axis (normalised here)
};

struct WingContour {
  Polyline leading_edge;   // shoulder, wrist, hand tip, wing tip
  Polyline trailing_edge;  // trailing root point, feather tips innermost to outermost (last = tip)
};

/// The trailing root point R_T (see above), m.
Vec3 trailing_root_point(const WingPoints& wing);

/// Builds the contour. FLAPSIM_CHECK fails on fewer than 2 feather tips, on repeated points, or
/// if the s4 tip is not behind the shoulder along x_B (the root chord would vanish).
WingContour build_wing_contour(const WingPoints& wing);

}  // namespace flapsim::geometry
