#include "flapsim/liftingline/sheet.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::liftingline {

void Affine::add(int idx, double weight) {
  for (int i = 0; i < n; ++i)
    if (j[i] == idx) {
      w[i] += weight;
      return;
    }
  j.push_back(idx);
  w.push_back(weight);
  ++n;
}

double Affine::operator()(const std::vector<double>& g) const {
  double c = c0;
  for (int i = 0; i < n; ++i) c += w[i] * g[j[i]];
  return c;
}

namespace {

/// Interval k of a sorted eta array containing e (eta[k] <= e <= eta[k+1]) and the fraction t.
std::size_t interval(const std::vector<double>& eta, double e, double& t) {
  auto it = std::upper_bound(eta.begin(), eta.end(), e);
  std::size_t k = static_cast<std::size_t>(it - eta.begin());
  k = std::clamp<std::size_t>(k, 1, eta.size() - 1) - 1;
  const double d = eta[k + 1] - eta[k];
  t = d > 0 ? std::clamp((e - eta[k]) / d, 0.0, 1.0) : 0.0;
  return k;
}

}  // namespace

std::vector<double> front_nodes(const LineGeometry& now, double spacing) {
  FLAPSIM_CHECK(spacing > 0, "sheet spacing must be > 0");
  double len = 0;
  for (std::size_t k = 0; k + 1 < now.size(); ++k) len += (now[k + 1].x - now[k].x).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / spacing - 1e-9)));
  std::vector<double> nodes(n + 1);
  for (int q = 0; q <= n; ++q) nodes[q] = double(q) / n;
  return nodes;
}

namespace {

/// Reconstruction variable of the arc fraction, theta = acos(1 - 2 eta) in [0, pi] (Glauert's
/// angle: eta = (1 - cos theta)/2).
double theta_of(double eta) { return std::acos(std::clamp(1 - 2 * eta, -1.0, 1.0)); }

/// Slope dGamma/dtheta at every point, affine in the point circulations: at an interior point
/// the derivative of the parabola through it and its two neighbours, at an end point that of
/// the parabola through the first (last) three points; with coincident neighbours or only two
/// points, the chord slope.
std::vector<Affine> point_slopes(const std::vector<double>& th) {
  const std::size_t n = th.size();
  std::vector<Affine> d(n);
  auto chord = [&](Affine& a, std::size_t k, double w) {  // a += w (G_k+1 - G_k) / h_k
    const double hk = th[k + 1] - th[k];
    if (!(hk > 0)) return;
    a.add(static_cast<int>(k + 1), w / hk);
    a.add(static_cast<int>(k), -w / hk);
  };
  auto h = [&](std::size_t k) { return th[k + 1] - th[k]; };
  for (std::size_t k = 0; k < n; ++k) {
    if (n == 2) {
      chord(d[k], 0, 1.0);
    } else if (k == 0 || k + 1 == n) {  // one-sided: near interval a, next one b
      const std::size_t ia = k == 0 ? 0 : n - 2, ib = k == 0 ? 1 : n - 3;
      const double ha = h(ia), hb = h(ib);
      if (hb > 0 && ha > 0) {
        chord(d[k], ia, (2 * ha + hb) / (ha + hb));
        chord(d[k], ib, -ha / (ha + hb));
      } else {
        chord(d[k], ha > 0 ? ia : ib, 1.0);
      }
    } else {
      const double hl = h(k - 1), hr = h(k);
      if (hl > 0 && hr > 0) {
        chord(d[k], k - 1, hr / (hl + hr));
        chord(d[k], k, hl / (hl + hr));
      } else {
        chord(d[k], hl > 0 ? k - 1 : k, 1.0);
      }
    }
  }
  return d;
}

/// a += weight * integral over [e0, e1] (a part of interval k) of Gamma d eta, Gamma the cubic
/// Hermite interpolant in theta (th: the points' theta, slope: dGamma/dtheta there); 5-point
/// Gauss-Legendre in theta with d eta = sin(theta)/2 d theta (the integrand, a cubic times a
/// sine over at most one point interval, is integrated to ~1e-10 relative).
void add_integral(Affine& a, const std::vector<double>& th, const std::vector<Affine>& slope,
                  std::size_t k, double e0, double e1, double weight) {
  const double S = th[k + 1] - th[k];
  if (!(S > 0) || !(e1 > e0)) return;
  const double s0 = theta_of(e0), s1 = theta_of(e1);
  static constexpr double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                   0.5384693101056831, 0.9061798459386640};
  static constexpr double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                   0.4786286704993665, 0.2369268850561891};
  double w00 = 0, w01 = 0, w10 = 0, w11 = 0;  // weights of G_k, G_k+1, S G'_k, S G'_k+1
  for (int q = 0; q < 5; ++q) {
    const double sg = 0.5 * (s0 + s1) + 0.5 * (s1 - s0) * gx[q];
    const double J = weight * 0.25 * (s1 - s0) * gw[q] * std::sin(sg);
    const double t = std::clamp((sg - th[k]) / S, 0.0, 1.0);
    w00 += J * (2 * t * t * t - 3 * t * t + 1);
    w10 += J * (t * t * t - 2 * t * t + t);
    w01 += J * (-2 * t * t * t + 3 * t * t);
    w11 += J * (t * t * t - t * t);
  }
  a.add(static_cast<int>(k), w00);
  a.add(static_cast<int>(k + 1), w01);
  for (int q = 0; q < slope[k].n; ++q) a.add(slope[k].j[q], S * w10 * slope[k].w[q]);
  for (int q = 0; q < slope[k + 1].n; ++q) a.add(slope[k + 1].j[q], S * w11 * slope[k + 1].w[q]);
}

}  // namespace

Sheet build_sheet(const LineGeometry& now, const BackEdge& back, double spacing) {
  FLAPSIM_CHECK(back.x.size() >= 2 && back.x.size() == back.eta.size(),
                "back edge needs >= 2 points with their arc fractions");
  FLAPSIM_CHECK(back.panel_eta.size() >= 2 && back.panel_gamma.size() + 1 == back.panel_eta.size(),
                "back edge panels: one circulation per panel");
  const std::vector<double> eta_now = arc_fraction(now);
  Sheet sh;
  sh.front_eta = front_nodes(now, spacing);
  const std::size_t NF = sh.front_eta.size() - 1;
  // Front panel circulation: mean over the panel of the reconstructed point circulation (a
  // panel may span several points).
  std::vector<double> th(eta_now.size());
  for (std::size_t k = 0; k < eta_now.size(); ++k) th[k] = theta_of(eta_now[k]);
  const std::vector<Affine> slope = point_slopes(th);
  sh.front_gamma.resize(NF);
  for (std::size_t f = 0; f < NF; ++f) {
    const double e0 = sh.front_eta[f], e1 = sh.front_eta[f + 1];
    double t;
    const std::size_t k0 = interval(eta_now, e0, t), k1 = interval(eta_now, e1, t);
    for (std::size_t k = k0; k <= k1; ++k)
      add_integral(sh.front_gamma[f], th, slope, k, std::max(e0, eta_now[k]),
                   std::min(e1, eta_now[k + 1]), 1.0 / (e1 - e0));
  }

  // Lattice nodes: union of front and back panel nodes.
  std::vector<double> u = sh.front_eta;
  u.insert(u.end(), back.panel_eta.begin(), back.panel_eta.end());
  std::sort(u.begin(), u.end());
  std::vector<double> nodes{u.front()};
  for (double e : u)
    if (e - nodes.back() > 1e-12) nodes.push_back(e);
  nodes.back() = 1.0;
  const std::size_t J = nodes.size(), S = J - 1;

  std::vector<Vec3> F(J), B(J);
  for (std::size_t i = 0; i < J; ++i) {
    double t;
    const std::size_t k = interval(eta_now, nodes[i], t);
    F[i] = (1 - t) * now[k].x + t * now[k + 1].x;
    const std::size_t kb = interval(back.eta, nodes[i], t);
    B[i] = (1 - t) * back.x[kb] + t * back.x[kb + 1];
  }
  double path = 0;
  for (std::size_t i = 0; i < J; ++i) path = std::max(path, (F[i] - B[i]).norm());
  // 5 % slack: a path of U dt = spacing plus a small downwash stays one level.
  const int M = std::max(1, static_cast<int>(std::ceil(path / spacing - 0.05)));
  sh.levels = M;
  sh.nodes = J;

  // Lattice panel values: front (affine) and back (number), piecewise constant per panel.
  std::vector<const Affine*> gnew(S);
  std::vector<double> gold(S);
  for (std::size_t s = 0; s < S; ++s) {
    const double mid = 0.5 * (nodes[s] + nodes[s + 1]);
    double t;
    gnew[s] = &sh.front_gamma[interval(sh.front_eta, mid, t)];
    gold[s] = back.panel_gamma[interval(back.panel_eta, mid, t)];
  }
  auto P = [&](std::size_t i, int m) -> Vec3 { return B[i] + (double(m) / M) * (F[i] - B[i]); };
  auto add_ring = [&](Affine& e, std::size_t s, int m, double sign) {  // e += sign * C_sm
    const double f = double(m + 1) / M;
    e.c0 += sign * (1 - f) * gold[s];
    for (int q = 0; q < gnew[s]->n; ++q) e.add(gnew[s]->j[q], sign * f * gnew[s]->w[q]);
  };

  sh.elements.reserve(S * M + J * M + NF);
  for (int m = 0; m < M; ++m) {
    for (std::size_t s = 0; s < S; ++s) {  // spanwise: -(G_new - G_old)/M
      Element e;
      e.a = P(s, m);
      e.b = P(s + 1, m);
      e.strength.c0 = gold[s] / M;
      for (int q = 0; q < gnew[s]->n; ++q) e.strength.add(gnew[s]->j[q], -gnew[s]->w[q] / M);
      sh.elements.push_back(e);
    }
    for (std::size_t i = 0; i < J; ++i) {  // trailing: C_(i,m) - C_(i-1,m)
      Element e;
      e.a = P(i, m);
      e.b = P(i, m + 1);
      if (i < S) add_ring(e.strength, i, m, 1.0);
      if (i > 0) add_ring(e.strength, i - 1, m, -1.0);
      sh.elements.push_back(e);
    }
  }
  for (std::size_t f = 0; f < NF; ++f) {  // bound line on the front panels
    Element e;
    double t;
    std::size_t k = interval(eta_now, sh.front_eta[f], t);
    e.a = (1 - t) * now[k].x + t * now[k + 1].x;
    k = interval(eta_now, sh.front_eta[f + 1], t);
    e.b = (1 - t) * now[k].x + t * now[k + 1].x;
    e.strength = sh.front_gamma[f];
    e.bound = true;
    sh.elements.push_back(e);
  }
  return sh;
}

void sheet_particles(const Sheet& s, const std::vector<double>& gamma_now, bool bound, double vol,
                     std::vector<VortexParticle>& out) {
  for (const Element& e : s.elements) {
    if (e.bound != bound) continue;
    VortexParticle p;
    p.x = 0.5 * (e.a + e.b);
    p.alpha = e.strength(gamma_now) * (e.b - e.a);
    p.vol = vol;
    out.push_back(p);
  }
}

}  // namespace flapsim::liftingline
