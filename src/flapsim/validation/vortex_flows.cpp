// Closed-form vortex flows (vortex_flows.hpp).
#include "flapsim/validation/vortex_flows.hpp"

#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::validation {

using vpm::Grid;
using vpm::VectorField;

VectorField gaussian_ring(const Grid& g, const RingSpec& ring) {
  FLAPSIM_CHECK(ring.R > 0 && ring.a > 0, "ring radius and core must be positive");
  FLAPSIM_CHECK(ring.modes.size() == ring.amp.size(), "one amplitude per perturbation mode");
  FLAPSIM_CHECK(ring.phase.empty() || ring.phase.size() == ring.modes.size(), "one phase per mode");
  const Vec3 ez = ring.axis.normalized();
  // Orthonormal frame (e1, e2, ez) of the ring plane.
  Vec3 e1 = (std::fabs(ez[0]) < 0.9 ? Vec3::UnitX() : Vec3::UnitY());
  e1 = (e1 - e1.dot(ez) * ez).normalized();
  const Vec3 e2 = ez.cross(e1);
  VectorField w = make_vector_field(g);
  const double w0 = ring.gamma / (kPi * ring.a * ring.a);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Vec3 r = g.node(i, j, k) - ring.center;
        const double z = r.dot(ez), x1 = r.dot(e1), x2 = r.dot(e2);
        const double rho = std::hypot(x1, x2);
        if (rho == 0.0) continue;
        const double th = std::atan2(x2, x1);
        double Rt = ring.R;
        for (std::size_t m = 0; m < ring.modes.size(); ++m)
          Rt += ring.R * ring.amp[m] *
                std::cos(ring.modes[m] * th + (ring.phase.empty() ? 0.0 : ring.phase[m]));
        const double s2 = (rho - Rt) * (rho - Rt) + z * z;
        const double om = w0 * std::exp(-s2 / (ring.a * ring.a));
        const Vec3 eth = (-x2 * e1 + x1 * e2) / rho;
        const std::size_t id = g.index(i, j, k);
        for (int c = 0; c < 3; ++c) w.c[c][id] = om * eth[c];
      }
  return w;
}

double saffman_gaussian_constant() {
  const double euler_gamma = 0.57721566490153286061;
  return 0.5 * (1.0 + std::log(2.0) - euler_gamma);
}

double saffman_gaussian_speed(double gamma, double R, double a) {
  return gamma / (4.0 * kPi * R) * (std::log(8.0 * R / a) - saffman_gaussian_constant());
}

double ring_axial_position(const Grid& g, const VectorField& omega, const Vec3& center,
                           const Vec3& axis) {
  const Vec3 ez = axis.normalized();
  double num = 0.0, den = 0.0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::size_t id = g.index(i, j, k);
        const Vec3 r = g.node(i, j, k) - center;
        const Vec3 w(omega.c[0][id], omega.c[1][id], omega.c[2][id]);
        const double pz = r.cross(w).dot(ez);
        num += r.dot(ez) * pz;
        den += pz;
      }
  FLAPSIM_CHECK(den != 0.0, "ring_axial_position: no impulse along the axis");
  return center.dot(ez) + num / den;
}

double lamb_oseen_omega(double gamma, double sigma, double r) {
  return gamma / (kPi * sigma * sigma) * std::exp(-r * r / (sigma * sigma));
}

double lamb_oseen_circulation(double gamma, double sigma, double r) {
  return gamma * (1.0 - std::exp(-r * r / (sigma * sigma)));
}

VectorField lamb_oseen_column(const Grid& g, double x0, double y0, double gamma, double sigma) {
  VectorField w = make_vector_field(g);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Vec3 x = g.node(i, j, k);
        w.c[2][g.index(i, j, k)] = lamb_oseen_omega(gamma, sigma, std::hypot(x[0] - x0, x[1] - y0));
      }
  return w;
}

}  // namespace flapsim::validation
