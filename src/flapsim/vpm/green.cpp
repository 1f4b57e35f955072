// Regularised Green's functions (formulas in green.hpp).
#include "flapsim/vpm/green.hpp"

#include <array>
#include <cmath>

#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"

namespace flapsim::vpm {
namespace {

// Gauss-Legendre nodes/weights on [-1, 1], 8 points, computed once by Newton iteration.
struct GaussLegendre8 {
  std::array<double, 8> x{}, w{};
  GaussLegendre8() {
    constexpr int n = 8;
    for (int i = 0; i < n; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
      double dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};
const GaussLegendre8& gl8() {
  static const GaussLegendre8 q;
  return q;
}

double e1(double x) { return -std::expint(-x); }  // exponential integral E1, x > 0

// d = 2, kappa > 0: (1/4pi) int_a^inf exp(-s k^2 - r^2/(4s)) ds/s and its r-derivative, by
// s = a e^u: int_0^inf exp(-b e^u - x e^-u) du with b = a k^2, x = r^2/(4a).
GreenSample hantush(double r, double a, double kappa) {
  const double b = a * kappa * kappa, x = r * r / (4.0 * a);
  if (x > 40.0) {  // the lower end of the s-integral contributes < E1(40) ~ 1e-19
    return {std::cyl_bessel_k(0.0, kappa * r) / (2.0 * kPi),
            -kappa * std::cyl_bessel_k(1.0, kappa * r) / (2.0 * kPi)};
  }
  const double umax = std::log(std::max(60.0 / b, 1.0)) + 1.0;
  const int panels = std::max(4, int(std::ceil(umax / 0.2)));
  const double du = umax / panels;
  const auto& q = gl8();
  double I = 0.0, J = 0.0;
  for (int p = 0; p < panels; ++p) {
    for (int i = 0; i < 8; ++i) {
      const double u = du * (p + 0.5 + 0.5 * q.x[i]);
      const double f = std::exp(-b * std::exp(u) - x * std::exp(-u)) * 0.5 * du * q.w[i];
      I += f;
      J += f * std::exp(-u);
    }
  }
  // d/dr exp(-x e^-u) = -(r/(2a)) e^-u (...)
  return {I / (4.0 * kPi), -(r / (2.0 * a)) * J / (4.0 * kPi)};
}

// int_a^inf H(s) ds (the order-2 kernel) and its r-derivative.
GreenSample order2(int d, double r, double kappa, double a) {
  const double c = 2.0 * std::sqrt(a);  // = sqrt(2) eps
  switch (d) {
    case 3: {
      const double x = r / c;
      if (x < 0.1) {  // erf(x)/x series: (2/sqrt pi) sum (-1)^n x^2n / (n! (2n+1))
        double g = 0.0, dg = 0.0, term = 1.0;
        for (int n = 0; n < 10; ++n) {
          g += term / (2 * n + 1);
          if (n > 0) dg += term * 2 * n / (2 * n + 1) / x;
          term *= -x * x / (n + 1);
        }
        const double pre = 2.0 / std::sqrt(kPi) / (c * 4.0 * kPi);
        return {pre * g, pre * dg / c};
      }
      const double erfx = std::erf(x);
      const double gauss = 2.0 / std::sqrt(kPi) * std::exp(-x * x) / c;
      return {erfx / (4.0 * kPi * r), (gauss / r - erfx / (r * r)) / (4.0 * kPi)};
    }
    case 2: {
      if (kappa > 0.0) return hantush(r, a, kappa);
      if (r == 0.0) return {-(std::log(4.0 * a) - 0.57721566490153286) / (4.0 * kPi), 0.0};
      const double x = r * r / (4.0 * a);
      return {-(std::log(r) + 0.5 * e1(x)) / (2.0 * kPi), std::expm1(-x) / (2.0 * kPi * r)};
    }
    case 1: {
      const double z = r;
      if (kappa == 0.0) {
        return {-0.5 * z * std::erf(z / c) - std::sqrt(a / kPi) * std::exp(-z * z / (4.0 * a)),
                -0.5 * std::erf(z / c)};
      }
      const double sa = std::sqrt(a), x1 = sa * kappa - z / c, x2 = sa * kappa + z / c;
      const double t1 = std::exp(-kappa * z) * std::erfc(x1);
      const double e2 = std::erfc(x2);
      const double t2 = e2 > 0.0 ? std::exp(kappa * z + std::log(e2)) : 0.0;
      return {(t1 + t2) / (4.0 * kappa), 0.25 * (t2 - t1)};
    }
    case 0:
      if (kappa == 0.0) return {0.0, 0.0};
      return {std::exp(-a * kappa * kappa) / (kappa * kappa), 0.0};
  }
  FLAPSIM_CHECK(false, "regularised_green: d must be 0..3");
  return {};
}

}  // namespace

double smoothing_symbol(double K, double eps, int order) {
  const double s = 0.5 * K * K * eps * eps;
  double sum = 0.0, term = 1.0;
  for (int j = 0; j < order / 2; ++j) {
    sum += term;
    term *= s / (j + 1);
  }
  return std::exp(-s) * sum;
}

GreenSample regularised_green(int d, double r, double kappa, double eps, int order) {
  FLAPSIM_CHECK(d >= 0 && d <= 3, "regularised_green: d must be 0..3");
  FLAPSIM_CHECK(order == 2 || order == 4 || order == 6 || order == 8,
                "regularised_green: order must be 2, 4, 6 or 8");
  FLAPSIM_CHECK(r >= 0.0 && eps > 0.0 && kappa >= 0.0, "regularised_green: r, kappa >= 0, eps > 0");
  FLAPSIM_CHECK(d < 3 || kappa == 0.0, "regularised_green: kappa must be 0 with 3 unbounded axes");
  const double a = 0.5 * eps * eps;
  GreenSample out = order2(d, r, kappa, a);
  if (order == 2) return out;
  // Higher-order terms: sum_{j=1}^{m/2-1} a^j/j! (-d/da)^(j-1) H(a). With L1 = d ln H/da,
  // L2 = dL1/da: H' = H L1, H'' = H (L1^2 + L2); d/dr of H, L1, L2 below.
  const double k2 = kappa * kappa, r2 = r * r;
  const double H = std::exp(-a * k2 - r2 / (4.0 * a)) * std::pow(4.0 * kPi * a, -0.5 * d);
  const double L1 = -d / (2.0 * a) - k2 + r2 / (4.0 * a * a);
  const double L2 = d / (2.0 * a * a) - r2 / (2.0 * a * a * a);
  const double Hr = -r / (2.0 * a) * H;  // dH/dr
  const double L1r = r / (2.0 * a * a);  // dL1/dr
  const double L2r = -r / (a * a * a);   // dL2/dr
  // j = 1: a H
  out.g += a * H;
  out.dg_dr += a * Hr;
  if (order >= 6) {  // j = 2: -(a^2/2) H L1
    out.g += -0.5 * a * a * H * L1;
    out.dg_dr += -0.5 * a * a * (Hr * L1 + H * L1r);
  }
  if (order >= 8) {  // j = 3: (a^3/6) H (L1^2 + L2)
    out.g += a * a * a / 6.0 * H * (L1 * L1 + L2);
    out.dg_dr += a * a * a / 6.0 * (Hr * (L1 * L1 + L2) + H * (2.0 * L1 * L1r + L2r));
  }
  return out;
}

}  // namespace flapsim::vpm
