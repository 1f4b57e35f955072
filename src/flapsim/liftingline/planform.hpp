// Simple wing geometries for validation cases, tests and benchmarks (not a bird wing: that is
// built by bird/ from the skeleton, appendix C).
//
// A straight planar wing along +Y in a stream along -X: chord direction e_chord =
// (-cos i, 0, sin i) (leading edge forward, nose up by the geometric incidence i), line
// direction +Y, up = chord x line = (-sin i, 0, -cos i) (mostly -Z: Z is down).
#pragma once

#include <functional>
#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/liftingline/line.hpp"

namespace flapsim::liftingline {

/// Points at spanwise stations y (m, increasing), quarter-chord points at centre + (0, y, 0),
/// chord(y) in m, incidence in rad, every point moving with velocity v (m/s).
LineGeometry straight_wing(const std::vector<double>& y, const std::function<double(double)>& chord,
                           double incidence, const Vec3& centre, const Vec3& v);

/// n + 1 stations y_k = -(b/2) cos(pi k / n), k = 0..n (tips included), m.
std::vector<double> cosine_stations(double b, int n);

/// Elliptic chord c0 sqrt(1 - (2y/b)^2) (0 outside the span), m.
double elliptic_chord(double y, double b, double c0);

}  // namespace flapsim::liftingline
