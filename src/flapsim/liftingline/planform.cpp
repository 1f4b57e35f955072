#include "flapsim/liftingline/planform.hpp"

#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::liftingline {

LineGeometry straight_wing(const std::vector<double>& y, const std::function<double(double)>& chord,
                           double incidence, const Vec3& centre, const Vec3& v) {
  LineGeometry g(y.size());
  const Vec3 ec(-std::cos(incidence), 0, std::sin(incidence));
  for (std::size_t k = 0; k < y.size(); ++k) {
    g[k].x = centre + Vec3(0, y[k], 0);
    g[k].chord = chord(y[k]);
    g[k].e_chord = ec;
    g[k].e_line = Vec3::UnitY();
    g[k].e_up = ec.cross(Vec3::UnitY());
    g[k].v = v;
  }
  return g;
}

std::vector<double> cosine_stations(double b, int n) {
  FLAPSIM_CHECK(n >= 1 && b > 0, "cosine_stations: n >= 1, b > 0");
  std::vector<double> y(n + 1);
  for (int k = 0; k <= n; ++k) y[k] = -0.5 * b * std::cos(kPi * k / n);
  y[0] = -0.5 * b;
  y[n] = 0.5 * b;
  if (n % 2 == 0) y[n / 2] = 0.0;
  return y;
}

double elliptic_chord(double y, double b, double c0) {
  const double e = 2 * y / b;
  return std::abs(e) >= 1 ? 0.0 : c0 * std::sqrt(1 - e * e);
}

}  // namespace flapsim::liftingline
