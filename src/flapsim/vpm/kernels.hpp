// Particle <-> grid interpolation kernels (1-D weights; 3-D weights are tensor products).
//
// M4' (Monaghan 1985): support 4 nodes, interpolating (W(0)=1, W(+-1)=0), reproduces polynomials
// up to degree 2 exactly (third-order accurate). M6' (the 6-node, C2, interpolating kernel of
// the same family, e.g. Cottet, Etancelin, Perignon & Picard 2014 "Lambda_4,2"): support 6 nodes,
// reproduces polynomials up to degree 3 (fourth order).
//
// Convention: for a point at grid coordinate s = (x - origin)/h, the kernel touches nodes
// i0 = floor(s) - (support/2 - 1) ... i0 + support - 1, with weights W(s - i).
#pragma once

#include <array>
#include <cmath>

namespace flapsim::vpm {

enum class Kernel { M4p, M6p };

/// Number of nodes a kernel touches per axis.
constexpr int kernel_support(Kernel k) { return k == Kernel::M4p ? 4 : 6; }

/// M4' weight at distance x (in units of h).
inline double m4p(double x) {
  x = std::fabs(x);
  if (x < 1.0) return 1.0 - 2.5 * x * x + 1.5 * x * x * x;
  if (x < 2.0) return 0.5 * (2.0 - x) * (2.0 - x) * (1.0 - x);
  return 0.0;
}

/// M6' (Lambda_4,2) weight at distance x (in units of h).
inline double m6p(double x) {
  x = std::fabs(x);
  const double x2 = x * x, x3 = x2 * x;
  if (x < 1.0)
    return -(1.0 / 12.0) * (x - 1.0) * (25.0 * x2 * x2 - 38.0 * x3 - 3.0 * x2 + 12.0 * x + 12.0);
  if (x < 2.0)
    return (1.0 / 24.0) * (x - 1.0) * (x - 2.0) * (25.0 * x3 - 114.0 * x2 + 153.0 * x - 48.0);
  if (x < 3.0) {
    const double d = x - 3.0;
    return -(1.0 / 24.0) * (x - 2.0) * d * d * d * (5.0 * x - 8.0);
  }
  return 0.0;
}

/// 1-D stencil of a point: first node index and the weights of the `support` nodes from it.
struct Stencil1 {
  int i0 = 0;
  std::array<double, 6> w{};
};

/// Stencil for grid coordinate s (= (x - origin)/h) with kernel k.
inline Stencil1 stencil1(Kernel k, double s) {
  Stencil1 st;
  const double fl = std::floor(s);
  const int half = kernel_support(k) / 2;
  st.i0 = static_cast<int>(fl) - (half - 1);
  const int m = kernel_support(k);
  for (int a = 0; a < m; ++a) {
    const double d = s - static_cast<double>(st.i0 + a);
    st.w[a] = (k == Kernel::M4p) ? m4p(d) : m6p(d);
  }
  return st;
}

}  // namespace flapsim::vpm
