// Closed-form fields of the Poisson solver's validation (poisson_fields.hpp).
#include "flapsim/validation/poisson_fields.hpp"

#include <array>
#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::validation {

using vpm::Grid;
using vpm::ScalarField;
using vpm::VectorField;

namespace {

// Truncated Taylor series sum_{i<=N} c[i] t^i (derivative n = n! c[n]).
template <int N>
struct Jet {
  std::array<double, N + 1> c{};
};
template <int N>
Jet<N> operator+(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  for (int i = 0; i <= N; ++i) r.c[i] = a.c[i] + b.c[i];
  return r;
}
template <int N>
Jet<N> operator-(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  for (int i = 0; i <= N; ++i) r.c[i] = a.c[i] - b.c[i];
  return r;
}
template <int N>
Jet<N> operator*(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  for (int n = 0; n <= N; ++n)
    for (int i = 0; i <= n; ++i) r.c[n] += a.c[i] * b.c[n - i];
  return r;
}
template <int N>
Jet<N> operator/(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r;
  for (int n = 0; n <= N; ++n) {
    double s = a.c[n];
    for (int i = 1; i <= n; ++i) s -= b.c[i] * r.c[n - i];
    r.c[n] = s / b.c[0];
  }
  return r;
}
template <int N>
Jet<N> constant(double v) {
  Jet<N> r;
  r.c[0] = v;
  return r;
}
template <int N>
Jet<N> exp(const Jet<N>& a) {
  Jet<N> r;
  r.c[0] = std::exp(a.c[0]);
  for (int n = 1; n <= N; ++n) {
    double s = 0.0;
    for (int k = 1; k <= n; ++k) s += k * a.c[k] * r.c[n - k];
    r.c[n] = s / n;
  }
  return r;
}

// Taylor coefficients of S at x (zero outside (0, 1) except the value).
template <int N>
Jet<N> step_series(double x, double sharp) {
  Jet<N> r;
  if (x <= 0.0) return r;
  if (x >= 1.0) return constant<N>(1.0);
  const double t = sharp * (1.0 / x - 1.0 / (1.0 - x));
  if (t > 700.0) return r;  // S and its derivatives below 1e-300
  if (t < -700.0) return constant<N>(1.0);
  Jet<N> X;
  X.c[0] = x;
  X.c[1] = 1.0;
  const Jet<N> one = constant<N>(1.0);
  const Jet<N> T = constant<N>(sharp) * (one / X - one / (one - X));
  return one / (one + exp(T));
}

}  // namespace

std::array<double, 4> smooth_step(double x, double sharp) {
  const Jet<3> s = step_series<3>(x, sharp);
  return {s.c[0], s.c[1], 2 * s.c[2], 6 * s.c[3]};
}

namespace {
// Phi, Phi', Phi'', f = lap Phi = A''/r, f' of the sphere vortex, Phi = A/r with
// A(r) = 2 S((r + R)/(2R)) - 1 (odd in r, 1 for r >= R), at radius r > 0.
struct Radial {
  double Phi = 0, dPhi = 0, d2Phi = 0, dPhi_r = 0, f = 0, df = 0;  // dPhi_r = Phi'/r
};
Radial sphere_radial(double r, double R, double sharp) {
  Radial o;
  if (r >= R) {
    o.Phi = 1.0 / r;
    o.dPhi = -1.0 / (r * r);
    o.d2Phi = 2.0 / (r * r * r);
    o.dPhi_r = o.dPhi / r;
    return o;
  }
  if (r < 0.02 * R) {
    // Odd Taylor series A = sum a_k r^k about 0 (k <= 9): avoids the cancellation of A/r^n.
    // The series of S about 1/2 converges for |dx| < ~0.3; here |dx| = r/(2R) < 0.01.
    const Jet<9> s = step_series<9>(0.5, sharp);
    double a[10];
    for (int k = 0; k <= 9; ++k) a[k] = (k % 2 == 1) ? 2.0 * s.c[k] / std::pow(2.0 * R, k) : 0.0;
    for (int k = 1; k <= 9; k += 2) {
      o.Phi += a[k] * std::pow(r, k - 1);
      if (k >= 3) {
        o.dPhi += (k - 1) * a[k] * std::pow(r, k - 2);
        o.d2Phi += (k - 1) * (k - 2) * a[k] * std::pow(r, k - 3);
        o.dPhi_r += (k - 1) * a[k] * std::pow(r, k - 3);
        o.f += k * (k - 1) * a[k] * std::pow(r, k - 3);
      }
      if (k >= 5) o.df += k * (k - 1) * (k - 3) * a[k] * std::pow(r, k - 4);
    }
    return o;
  }
  const auto s = smooth_step((r + R) / (2.0 * R), sharp);
  const double L = 2.0 * R;
  const double A = 2.0 * s[0] - 1.0, A1 = 2.0 * s[1] / L, A2 = 2.0 * s[2] / (L * L),
               A3 = 2.0 * s[3] / (L * L * L);
  o.Phi = A / r;
  o.dPhi = A1 / r - A / (r * r);
  o.d2Phi = A2 / r - 2 * A1 / (r * r) + 2 * A / (r * r * r);
  o.dPhi_r = o.dPhi / r;
  o.f = A2 / r;
  o.df = A3 / r - A2 / (r * r);
  return o;
}
}  // namespace

Vec3 SphereVortex::omega(const Vec3& x) const {
  const Vec3 d = x - centre;
  const double r = d.norm();
  if (r == 0.0) return Vec3::Zero();
  const Radial q = sphere_radial(r, R, sharpness);
  return W * q.df * (d / r).cross(axis);
}

Vec3 SphereVortex::psi(const Vec3& x) const {
  const Vec3 d = x - centre;
  const double r = d.norm();
  if (r == 0.0) return Vec3::Zero();
  const Radial q = sphere_radial(r, R, sharpness);
  return -W * q.dPhi_r * d.cross(axis);
}

Vec3 SphereVortex::velocity(const Vec3& x) const {
  const Vec3 d = x - centre;
  const double r = d.norm();
  if (r == 0.0)
    return W * axis * (sphere_radial(0.0, R, sharpness).f - sphere_radial(0.0, R, sharpness).d2Phi);
  const Radial q = sphere_radial(r, R, sharpness);
  const Vec3 e = d / r;
  const double ae = axis.dot(e);
  // (a.grad) grad Phi = Phi'' (a.e) e + (Phi'/r) (a - (a.e) e)
  return W * (axis * q.f - (q.d2Phi * ae * e + q.dPhi_r * (axis - ae * e)));
}

double SphereVortex::f(const Vec3& x) const {
  return sphere_radial((x - centre).norm(), R, sharpness).f;
}

double SphereVortex::phi(const Vec3& x) const {
  return sphere_radial((x - centre).norm(), R, sharpness).Phi;
}

Vec3 BumpBlob::omega(const Vec3& x) const {
  return W * sphere_radial((x - centre).norm(), R, sharpness).f;
}
Vec3 BumpBlob::psi(const Vec3& x) const {
  return -W * sphere_radial((x - centre).norm(), R, sharpness).Phi;
}
Vec3 BumpBlob::velocity(const Vec3& x) const {
  const Vec3 d = x - centre;
  return W.cross(sphere_radial(d.norm(), R, sharpness).dPhi_r * d);  // W x grad Phi
}

namespace {
// Column circulation Gamma/gamma = 2 S((1 + q)/2) - 1, q = rho^2/Rc^2: {value, d/drho}.
std::array<double, 2> column_gamma(double rho, double Rc, double sharp) {
  const double q = rho * rho / (Rc * Rc);
  if (q >= 1.0) return {1.0, 0.0};
  const auto s = smooth_step(0.5 * (1.0 + q), sharp);
  return {2.0 * s[0] - 1.0, s[1] * 2.0 * rho / (Rc * Rc)};
}
// P = S((rho - R0)/(Rc - R0)) K0(k rho), C-infinity since P = 0 for rho <= R0: P and 3 derivatives.
std::array<double, 4> column_P(double rho, double R0, double Rc, double k, double sharp) {
  const double L = Rc - R0;
  Jet<3> S = step_series<3>((rho - R0) / L, sharp);
  if (S.c[0] == 0.0 && S.c[1] == 0.0 && S.c[2] == 0.0 && S.c[3] == 0.0) return {0, 0, 0, 0};
  S.c[1] /= L;
  S.c[2] /= L * L;
  S.c[3] /= L * L * L;
  const double z = k * rho;
  const double K0 = std::cyl_bessel_k(0.0, z), K1 = std::cyl_bessel_k(1.0, z);
  const double d1 = -k * K1;                                                        // K0(k rho)'
  const double d2 = k * k * K0 + k * K1 / rho;                                      // ''
  const double d3 = -k * k * k * K1 - k * k / rho * K0 - 2 * k * K1 / (rho * rho);  // '''
  Jet<3> b;
  b.c = {K0, d1, d2 / 2, d3 / 6};
  const Jet<3> P = S * b;
  return {P.c[0], P.c[1], 2 * P.c[2], 6 * P.c[3]};
}
}  // namespace

Vec3 PerturbedColumn::omega(const Vec3& x) const {
  const double dx = x.x() - x0, dy = x.y() - y0, rho = std::hypot(dx, dy);
  const double q = rho * rho / (Rc * Rc);
  // omega_z = Gamma'/(2 pi rho) = gamma S'((1+q)/2) / (pi Rc^2)
  Vec3 w(0.0, 0.0,
         q < 1.0 ? gamma * smooth_step(0.5 * (1.0 + q), sharpness)[1] / (kPi * Rc * Rc) : 0.0);
  if (amp != 0.0 && rho > 0.0) {
    const double k = 2.0 * kPi * mode / Lz;
    const auto P = column_P(rho, R0, Rc, k, sharpness);
    const double dQ = P[3] + P[2] / rho - P[1] / (rho * rho) - k * k * P[1];
    const double ck = std::cos(k * x.z());
    w += amp * dQ * ck * Vec3(dy / rho, -dx / rho, 0.0);
  }
  return w;
}

Vec3 PerturbedColumn::velocity(const Vec3& x) const {
  const double dx = x.x() - x0, dy = x.y() - y0, rho = std::hypot(dx, dy);
  if (rho == 0.0) return Vec3::Zero();
  const double ut = gamma * column_gamma(rho, Rc, sharpness)[0] / (2.0 * kPi * rho);
  Vec3 u(-ut * dy / rho, ut * dx / rho, 0.0);
  if (amp != 0.0) {
    const double k = 2.0 * kPi * mode / Lz;
    const auto P = column_P(rho, R0, Rc, k, sharpness);
    const double Q = P[2] + P[1] / rho - k * k * P[0];
    const double ck = std::cos(k * x.z()), sk = std::sin(k * x.z());
    u += amp * Vec3(k * P[1] * sk * dx / rho, k * P[1] * sk * dy / rho, (k * k * P[0] + Q) * ck);
  }
  return u;
}

void sample(const Grid& g, const std::function<Vec3(const Vec3&)>& fn, VectorField& out) {
  for (auto& c : out.c) c.assign(g.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Vec3 v = fn(g.node(i, j, k));
        const std::size_t id = g.index(i, j, k);
        for (int c = 0; c < 3; ++c) out.c[c][id] = v[c];
      }
}

void sample(const Grid& g, const std::function<double(const Vec3&)>& fn, ScalarField& out) {
  out.v.assign(g.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) out.v[g.index(i, j, k)] = fn(g.node(i, j, k));
}

FieldError field_error(const VectorField& a, const VectorField& b) {
  const std::size_t n = b.c[0].size();
  for (int c = 0; c < 3; ++c)
    FLAPSIM_CHECK(a.c[c].size() == n && b.c[c].size() == n, "field_error: size mismatch");
  double emax = 0, bmax = 0, e2 = 0, b2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double de = 0, db = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = a.c[c][i] - b.c[c][i];
      de += d * d;
      db += b.c[c][i] * b.c[c][i];
    }
    emax = std::max(emax, de);
    bmax = std::max(bmax, db);
    e2 += de;
    b2 += db;
  }
  return {std::sqrt(emax / bmax), std::sqrt(e2 / b2)};
}

FieldError field_error(const ScalarField& a, const ScalarField& b) {
  FLAPSIM_CHECK(a.v.size() == b.v.size(), "field_error: size mismatch");
  double emax = 0, bmax = 0, e2 = 0, b2 = 0;
  for (std::size_t i = 0; i < b.v.size(); ++i) {
    const double d = a.v[i] - b.v[i];
    emax = std::max(emax, std::abs(d));
    bmax = std::max(bmax, std::abs(b.v[i]));
    e2 += d * d;
    b2 += b.v[i] * b.v[i];
  }
  return {emax / bmax, std::sqrt(e2 / b2)};
}

}  // namespace flapsim::validation
