// Polylines with arc-length parameterisation (geometry module).
//
// A Polyline is an open chain of 3-D points (m; frame I wherever flapsim uses it). It is
// parameterised by its normalised arc length sigma in [0, 1]: 0 at the first vertex, 1 at the
// last. The wing contour (leading and trailing edges) is a pair of polylines, and the
// lifting-line extraction places its sections by sigma on each edge.
#pragma once

#include <vector>

#include "flapsim/core/types.hpp"

namespace flapsim::geometry {

struct Polyline {
  std::vector<Vec3> points;  // vertices, m
  std::vector<double> arc;   // arc length from the first vertex to each vertex, m (arc[0] = 0)
  double length() const { return arc.back(); }
};

/// Builds a polyline from >= 2 finite vertices. FLAPSIM_CHECK fails if a segment is shorter
/// than 1e-12 times the total length (a repeated vertex would make sigma ambiguous).
Polyline make_polyline(std::vector<Vec3> points);

/// Point at normalised arc length sigma. Outside [0, 1] the first / last segment is extended
/// linearly (iterative solvers may step there; their final results are checked to be inside).
Vec3 point_at(const Polyline& line, double sigma);

/// Unit tangent (first vertex -> last) of the segment holding sigma; at an inner vertex, the
/// segment after it.
Vec3 tangent_at(const Polyline& line, double sigma);

/// n >= 2 points evenly spaced in arc length, first and last vertex included.
std::vector<Vec3> sample(const Polyline& line, int n);

/// Nearest point of a segment [a, b] to x; t in [0, 1] is its position on the segment.
struct SegmentPoint {
  Vec3 point;
  double t;
  double distance;  // m
};
SegmentPoint nearest_on_segment(const Vec3& x, const Vec3& a, const Vec3& b);

/// Nearest point of the polyline to x (ties: the first segment).
struct PolylinePoint {
  Vec3 point;
  double sigma;
  double distance;  // m
};
PolylinePoint nearest_point(const Polyline& line, const Vec3& x);

}  // namespace flapsim::geometry
