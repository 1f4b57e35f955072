// Regularised Green's functions of the Poisson solver (poisson.hpp), in real space along the
// unbounded axes and per Fourier mode of the periodic axes.
//
// With d unbounded axes and the periodic axes' wavenumber magnitude kappa, the kernel solves
//   -(lap_d - kappa^2) G = zeta_eps,   zeta^(K) = exp(-a K^2) sum_{j<m/2} (a K^2)^j / j!,
// a = eps^2/2, K^2 = k_d^2 + kappa^2 (Hejlesen et al. 2013/2015: Gaussian-based smoothing of
// order m). Writing H(s) = exp(-s kappa^2) (4 pi s)^(-d/2) exp(-r^2/(4 s)) (the heat kernel
// times the periodic factor), since exp(-aK^2)/K^2 = int_a^inf exp(-sK^2) ds and
// K^2 -> -d/da on H,
//   G = int_a^inf H(s) ds + sum_{j=1}^{m/2-1} a^j/j! (-d/da)^(j-1) H(a).
// The integral is closed form except for d = 2, kappa > 0 (a leaky-aquifer/incomplete Bessel
// function), done by Gauss-Legendre quadrature where it differs from K0(kappa r)/(2 pi):
//   d = 3:           erf(r/(sqrt2 eps))/(4 pi r)
//   d = 2, kappa=0:  -(ln r + E1(r^2/(2 eps^2))/2)/(2 pi)     (constant fixed by this choice)
//   d = 2, kappa>0:  K0(kappa r)/(2 pi) - (1/4pi) int_0^a exp(-s kappa^2 - r^2/(4s)) ds/s
//   d = 1, kappa=0:  -(z/2) erf(z/(2 sqrt a)) - sqrt(a/pi) exp(-z^2/(4a))
//   d = 1, kappa>0:  [e^{-kz} erfc(sqrt(a)k - z/(2sqrt a)) + e^{kz} erfc(sqrt(a)k + z/(2sqrt
//   a))]/(4k) d = 0:           zeta^(kappa)/kappa^2 (0 for kappa = 0)
#pragma once

namespace flapsim::vpm {

struct GreenSample {
  double g = 0.0;      // G [m^(2-d)]
  double dg_dr = 0.0;  // dG/dr [m^(1-d)] (radial derivative in the d unbounded axes)
};

/// Regularised Green's function (header comment). d: unbounded axes 0..3; r [m] distance in
/// them (r >= 0); kappa [1/m] wavenumber magnitude of the periodic axes (must be 0 for d = 3);
/// eps [m] smoothing length; order 2, 4, 6 or 8.
GreenSample regularised_green(int d, double r, double kappa, double eps, int order);

/// Fourier symbol zeta^(K) of the order-m smoothing at wavenumber K [1/m].
double smoothing_symbol(double K, double eps, int order);

}  // namespace flapsim::vpm
