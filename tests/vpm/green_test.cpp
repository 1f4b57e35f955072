// Regularised Green's functions (src/flapsim/vpm/green.hpp): far fields, derivatives, the
// Laplacian identity, and the consistency of the 3-D, 2-D, 1-D and 0-D (spectral) kernels, each
// of which is the Fourier transform of the previous along one more axis.
#include "flapsim/vpm/green.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/core/types.hpp"

namespace flapsim::vpm {
namespace {

constexpr double kEps = 0.1;  // m, smoothing length used throughout

TEST(Green, FarFieldIsTheSingularKernel) {
  // Beyond r = 10 eps the regularisation terms are below erfc(10/sqrt2) ~ 1e-23 and
  // exp(-50): every order must equal the singular Green's function to round-off (1e-12).
  const double r = 10.0 * kEps;
  for (int m : {2, 4, 6, 8}) {
    EXPECT_NEAR(regularised_green(3, r, 0, kEps, m).g, 1.0 / (4 * kPi * r), 1e-12);
    EXPECT_NEAR(regularised_green(2, r, 0, kEps, m).g, -std::log(r) / (2 * kPi), 1e-12);
    EXPECT_NEAR(regularised_green(2, r, 7.0, kEps, m).g,
                std::cyl_bessel_k(0.0, 7.0 * r) / (2 * kPi), 1e-12);
    EXPECT_NEAR(regularised_green(1, r, 0, kEps, m).g, -0.5 * r, 1e-12);
    EXPECT_NEAR(regularised_green(1, r, 3.0, kEps, m).g, std::exp(-3.0 * r) / 6.0, 1e-12);
  }
}

TEST(Green, RadialDerivativeMatchesFiniteDifferences) {
  // Central differences with step 1e-5 m have truncation error ~1e-10 relative here.
  const double dr = 1e-5;
  for (int d : {1, 2, 3})
    for (double kappa : {0.0, 5.0, 40.0}) {
      if (d == 3 && kappa > 0) continue;
      for (int m : {2, 4, 6, 8})
        for (double r : {0.03, 0.1, 0.3, 0.8}) {
          const auto g = regularised_green(d, r, kappa, kEps, m);
          const double fd = (regularised_green(d, r + dr, kappa, kEps, m).g -
                             regularised_green(d, r - dr, kappa, kEps, m).g) /
                            (2 * dr);
          EXPECT_NEAR(g.dg_dr, fd, 1e-7 * (std::abs(fd) + 1e-3))
              << "d " << d << " kappa " << kappa << " order " << m << " r " << r;
        }
    }
}

TEST(Green, LaplacianIsMinusTheSmoothingFunction) {
  // -lap G = zeta with zeta_2 = Gaussian g (std eps) and zeta_4 = g (5/2 - rho^2/2)
  // (Hejlesen et al. 2013). lap by differences of dG/dr (step 1e-5 m: error ~1e-9 relative).
  const double dr = 1e-5;
  for (double r : {0.02, 0.1, 0.2, 0.35}) {
    const double rho = r / kEps;
    const double g = std::exp(-0.5 * rho * rho) / std::pow(2 * kPi * kEps * kEps, 1.5);
    for (int m : {2, 4}) {
      const double zeta = m == 2 ? g : g * (2.5 - 0.5 * rho * rho);
      auto G = [&](double x) { return regularised_green(3, x, 0, kEps, m); };
      const double lap = (G(r + dr).dg_dr - G(r - dr).dg_dr) / (2 * dr) + 2.0 / r * G(r).dg_dr;
      EXPECT_NEAR(-lap, zeta, 1e-6 * std::abs(g)) << "order " << m << " r " << r;
    }
  }
}

TEST(Green, TwoDKernelTransformsIntoTheOneDKernel) {
  // G1(z; sqrt(k1^2 + k2^2)) = int G2(sqrt(z^2 + y^2); k1) cos(k2 y) dy: checks the 2-D
  // (quadrature, K0) kernel against the closed-form 1-D one. Trapezoid rule on a smooth,
  // exponentially decaying integrand (|y| < 12, K0(3*12) ~ 1e-16): error < 1e-10.
  const double k1 = 3.0, k2 = 4.0, dy = 2e-3, Y = 12.0;
  for (int m : {2, 6})
    for (double z : {0.0, 0.07, 0.3}) {
      double s = 0.0;
      for (double y = -Y; y <= Y + 1e-12; y += dy)
        s += regularised_green(2, std::hypot(z, y), k1, kEps, m).g * std::cos(k2 * y) * dy;
      const double g1 = regularised_green(1, z, 5.0, kEps, m).g;
      EXPECT_NEAR(s, g1, 1e-9 * std::abs(g1)) << "order " << m << " z " << z;
    }
}

TEST(Green, OneDKernelTransformsIntoTheSpectralSymbol) {
  // zeta^(K)/K^2 = int G1(|z|; k1) cos(k2 z) dz with K^2 = k1^2 + k2^2.
  const double k1 = 3.0, k2 = 12.0, dz = 1e-3, Z = 15.0;
  for (int m : {2, 4, 6, 8}) {
    double s = 0.0;
    for (double z = -Z; z <= Z + 1e-12; z += dz)
      s += regularised_green(1, std::abs(z), k1, kEps, m).g * std::cos(k2 * z) * dz;
    const double K = std::hypot(k1, k2);
    const double g0 = regularised_green(0, 0.0, K, kEps, m).g;
    EXPECT_NEAR(g0, smoothing_symbol(K, kEps, m) / (K * K), 1e-15);
    EXPECT_NEAR(s, g0, 1e-9 * g0) << "order " << m;
  }
}

TEST(Green, SmoothingSymbolHasTheNominalOrder) {
  // 1 - zeta^(K) = s^(m/2) / (m/2)! (1 + O(s)), s = K^2 eps^2/2: halving K at s = 0.02
  // divides it by 2^m up to a relative O(s) correction, i.e. log2 within ~0.03 of m.
  for (int m : {2, 4, 6, 8}) {
    const double K = 0.2 / kEps;
    const double ratio =
        (1 - smoothing_symbol(K, kEps, m)) / (1 - smoothing_symbol(K / 2, kEps, m));
    EXPECT_NEAR(std::log2(ratio), m, 0.05) << "order " << m;
  }
}

}  // namespace
}  // namespace flapsim::vpm
