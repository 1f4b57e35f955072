// The lifting line's geometry at one instant: a polyline of control points (paper section 2.2,
// appendix C: quarter-chord points, chord orthogonal to the line, up = chord x line).
//
// Everything may change from one step to the next: positions, chords, directions, velocities,
// and the number and placement of the points (appendix B: the wake does not depend on the
// discretisation). Nothing in liftingline assumes fixed points.
#pragma once

#include <string>
#include <vector>

#include "flapsim/core/types.hpp"

namespace flapsim::liftingline {

/// One control point; all vectors in the flow-domain frame D.
struct LinePoint {
  Vec3 x = Vec3::Zero();         ///< position of the quarter-chord point, m
  double chord = 0;              ///< chord length, m (>= 0; 0 at a pointed tip)
  Vec3 e_chord = Vec3::UnitX();  ///< unit, from the leading edge toward the trailing edge
  Vec3 e_line = Vec3::UnitY();   ///< unit, along the line, in the order of the points
  Vec3 e_up = Vec3::UnitZ();     ///< unit, e_chord x e_line (right-handed chord, line, up)
  Vec3 v = Vec3::Zero();         ///< velocity of the point, m/s
};

/// Points in order along the line (>= 2). The bound circulation is piecewise linear between
/// them and its vector sense is e_line (positive circulation lifts along e_up for a flow
/// coming toward the leading edge).
using LineGeometry = std::vector<LinePoint>;

/// Throws InputError (where = name) unless: >= 2 points, finite values, chords >= 0, unit
/// direction vectors (1e-6), e_chord orthogonal to e_line (1e-6), e_up = e_chord x e_line
/// (1e-6), consecutive points distinct and e_line pointing along the polyline.
void check_geometry(const LineGeometry& g, const std::string& name);

/// Normalised arc length eta_k in [0, 1] of each point (eta_0 = 0, eta_last = 1).
std::vector<double> arc_fraction(const LineGeometry& g);
/// Total length of the polyline, m.
double line_length(const LineGeometry& g);
/// Trapezoid weights w_k (m): half the lengths of the segments next to point k, so that
/// sum_k f_k w_k integrates a piecewise-linear f along the line exactly.
std::vector<double> span_weights(const LineGeometry& g);

}  // namespace flapsim::liftingline
