#include "flapsim/liftingline/line.hpp"

#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::liftingline {

void check_geometry(const LineGeometry& g, const std::string& name) {
  if (g.size() < 2)
    throw InputError(name,
                     "a lifting line needs at least 2 points, got " + std::to_string(g.size()));
  constexpr double tol = 1e-6;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const LinePoint& p = g[k];
    const std::string pt = "point " + std::to_string(k) + ": ";
    if (!p.x.allFinite() || !p.v.allFinite() || !std::isfinite(p.chord))
      throw InputError(name, pt + "non-finite position, velocity or chord");
    if (p.chord < 0) throw InputError(name, pt + "negative chord " + std::to_string(p.chord));
    if (std::abs(p.e_chord.norm() - 1) > tol || std::abs(p.e_line.norm() - 1) > tol ||
        std::abs(p.e_up.norm() - 1) > tol)
      throw InputError(name, pt + "chord, line and up directions must be unit vectors");
    if (std::abs(p.e_chord.dot(p.e_line)) > tol)
      throw InputError(name, pt + "chord direction is not orthogonal to the line direction");
    if ((p.e_up - p.e_chord.cross(p.e_line)).norm() > tol)
      throw InputError(name, pt + "up direction must be chord x line");
    if (k + 1 < g.size()) {
      const Vec3 d = g[k + 1].x - p.x;
      if (d.norm() <= 0) throw InputError(name, pt + "coincides with the next point");
      if (d.dot(p.e_line) <= 0 || d.dot(g[k + 1].e_line) <= 0)
        throw InputError(name, pt + "line direction points against the order of the points");
    }
  }
}

double line_length(const LineGeometry& g) {
  double L = 0;
  for (std::size_t k = 0; k + 1 < g.size(); ++k) L += (g[k + 1].x - g[k].x).norm();
  return L;
}

std::vector<double> arc_fraction(const LineGeometry& g) {
  std::vector<double> eta(g.size(), 0.0);
  for (std::size_t k = 1; k < g.size(); ++k) eta[k] = eta[k - 1] + (g[k].x - g[k - 1].x).norm();
  const double L = eta.back();
  for (double& e : eta) e /= L;
  eta.back() = 1.0;
  return eta;
}

std::vector<double> span_weights(const LineGeometry& g) {
  std::vector<double> w(g.size(), 0.0);
  for (std::size_t k = 0; k + 1 < g.size(); ++k) {
    const double l = (g[k + 1].x - g[k].x).norm();
    w[k] += 0.5 * l;
    w[k + 1] += 0.5 * l;
  }
  return w;
}

}  // namespace flapsim::liftingline
