#include "flapsim/geometry/polyline.hpp"

#include <algorithm>
#include <string>

#include "flapsim/core/error.hpp"

namespace flapsim::geometry {

Polyline make_polyline(std::vector<Vec3> points) {
  FLAPSIM_CHECK(points.size() >= 2,
                "a polyline needs at least 2 points, got " + std::to_string(points.size()));
  Polyline line;
  line.arc.assign(points.size(), 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    FLAPSIM_CHECK(points[i].allFinite(), "polyline vertex " + std::to_string(i) + " is not finite");
    if (i > 0) line.arc[i] = line.arc[i - 1] + (points[i] - points[i - 1]).norm();
  }
  const double total = line.arc.back();
  FLAPSIM_CHECK(total > 0.0, "polyline has zero length");
  for (std::size_t i = 1; i < points.size(); ++i) {
    FLAPSIM_CHECK(line.arc[i] - line.arc[i - 1] > 1e-12 * total,
                  "polyline segment " + std::to_string(i - 1) + " has zero length");
  }
  line.points = std::move(points);
  return line;
}

namespace {
// Index i of the segment [i, i+1] holding arc length s (clamped to the end segments).
std::size_t segment_of(const Polyline& line, double s) {
  const auto it = std::upper_bound(line.arc.begin(), line.arc.end(), s);
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - line.arc.begin(), 1)) - 1;
  return std::min(i, line.points.size() - 2);
}
}  // namespace

Vec3 point_at(const Polyline& line, double sigma) {
  if (sigma == 0.0) return line.points.front();
  if (sigma == 1.0) return line.points.back();
  const double s = sigma * line.length();
  const std::size_t i = segment_of(line, s);
  const double seg = line.arc[i + 1] - line.arc[i];
  const double t = (s - line.arc[i]) / seg;
  return line.points[i] + t * (line.points[i + 1] - line.points[i]);
}

Vec3 tangent_at(const Polyline& line, double sigma) {
  const std::size_t i = segment_of(line, sigma * line.length());
  return (line.points[i + 1] - line.points[i]).normalized();
}

std::vector<Vec3> sample(const Polyline& line, int n) {
  FLAPSIM_CHECK(n >= 2, "sample needs n >= 2, got " + std::to_string(n));
  std::vector<Vec3> out(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) out[k] = point_at(line, static_cast<double>(k) / (n - 1));
  out.front() = line.points.front();
  out.back() = line.points.back();
  return out;
}

SegmentPoint nearest_on_segment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0.0 ? (x - a).dot(ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const Vec3 p = a + t * ab;
  return {p, t, (x - p).norm()};
}

PolylinePoint nearest_point(const Polyline& line, const Vec3& x) {
  PolylinePoint best{line.points.front(), 0.0, (x - line.points.front()).norm()};
  for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
    const SegmentPoint q = nearest_on_segment(x, line.points[i], line.points[i + 1]);
    if (q.distance < best.distance) {
      const double s = line.arc[i] + q.t * (line.arc[i + 1] - line.arc[i]);
      best = {q.point, s / line.length(), q.distance};
    }
  }
  return best;
}

}  // namespace flapsim::geometry
