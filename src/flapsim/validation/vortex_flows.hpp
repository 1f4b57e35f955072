// Closed-form vortex flows: the initial conditions and references of the VPM validation
// drivers (vortex_ring.hpp, diffusion.hpp, outflow.hpp, reprojection.hpp) and of the solver's
// tests. Fields are sampled on a vpm::Grid; positions in frame D (m), SI units.
#pragma once

#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/vpm/grid.hpp"

namespace flapsim::validation {

/// A vortex ring with a Gaussian core: omega = Gamma/(pi a^2) exp(-s^2/a^2) e_theta, s the
/// distance to the core circle of radius R about `center`, in the plane normal to `axis`
/// (unit vector; the ring travels along +axis for Gamma > 0). Optional perturbation of the core
/// radius: R(theta) = R (1 + sum_m amp[m] cos(m theta + phase[m])) (the field is then not
/// exactly solenoidal: reproject it).
struct RingSpec {
  Vec3 center = Vec3::Zero();  ///< m
  Vec3 axis = Vec3::UnitZ();
  double R = 1.0;             ///< m, ring radius
  double a = 0.2;             ///< m, core radius of the Gaussian exp(-s^2/a^2)
  double gamma = 1.0;         ///< m^2/s, circulation
  std::vector<int> modes;     ///< azimuthal wavenumbers of the perturbation
  std::vector<double> amp;    ///< relative amplitudes (same length as modes)
  std::vector<double> phase;  ///< rad
};
vpm::VectorField gaussian_ring(const vpm::Grid& grid, const RingSpec& ring);

/// Saffman's speed of a thin ring with a Gaussian core (Saffman 1970, Stud. Appl. Math. 49,
/// 371-380; Saffman 1992, Vortex Dynamics, section 10.3):
/// U = Gamma/(4 pi R) (ln(8 R / a) - C), C = (1 + ln 2 - gamma_Euler)/2 = 0.557966...,
/// a the core radius of exp(-s^2/a^2) (a^2 = 4 nu t for the viscous ring). m/s.
double saffman_gaussian_speed(double gamma, double R, double a);
/// The constant C above.
double saffman_gaussian_constant();

/// Axial position (m) of a ring about `axis` through `center`: the impulse-weighted centroid
/// sum z p / sum p, p = (r x omega).axis, r = x - center, z = r.axis.
double ring_axial_position(const vpm::Grid& grid, const vpm::VectorField& omega, const Vec3& center,
                           const Vec3& axis);

/// Lamb-Oseen vortex column along z through (x0, y0): omega_z = Gamma/(pi s^2) exp(-r^2/s^2),
/// s^2 = sigma0^2 + 4 nu t (sigma = s at t). Returns omega_z at distance r (1/s).
double lamb_oseen_omega(double gamma, double sigma, double r);
/// Its circulation inside radius r: Gamma (1 - exp(-r^2/sigma^2)) (m^2/s).
double lamb_oseen_circulation(double gamma, double sigma, double r);
vpm::VectorField lamb_oseen_column(const vpm::Grid& grid, double x0, double y0, double gamma,
                                   double sigma);

}  // namespace flapsim::validation
