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
  FLAPSIM_CHECK(n < 4, "Affine: more than 4 point dependencies");
  j[n] = idx;
  w[n] = weight;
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
  const std::vector<double> eta = arc_fraction(now);
  std::vector<double> nodes{0.0};
  for (std::size_t k = 0; k + 1 < now.size(); ++k) {
    const double len = (now[k + 1].x - now[k].x).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / spacing - 1e-9)));
    for (int q = 1; q <= n; ++q) nodes.push_back(eta[k] + (eta[k + 1] - eta[k]) * q / n);
  }
  nodes.back() = 1.0;
  return nodes;
}

Sheet build_sheet(const LineGeometry& now, const BackEdge& back, double spacing) {
  FLAPSIM_CHECK(back.x.size() >= 2 && back.x.size() == back.eta.size(),
                "back edge needs >= 2 points with their arc fractions");
  FLAPSIM_CHECK(back.panel_eta.size() >= 2 && back.panel_gamma.size() + 1 == back.panel_eta.size(),
                "back edge panels: one circulation per panel");
  const std::vector<double> eta_now = arc_fraction(now);
  Sheet sh;
  sh.front_eta = front_nodes(now, spacing);
  const std::size_t NF = sh.front_eta.size() - 1;
  // Front panel circulation: mean of the piecewise-linear point circulation over the panel
  // (each front panel lies inside one point interval k).
  sh.front_gamma.resize(NF);
  for (std::size_t f = 0; f < NF; ++f) {
    double tm;
    const std::size_t k = interval(eta_now, 0.5 * (sh.front_eta[f] + sh.front_eta[f + 1]), tm);
    const double d = eta_now[k + 1] - eta_now[k];
    const double t0 = std::clamp((sh.front_eta[f] - eta_now[k]) / d, 0.0, 1.0);
    const double t1 = std::clamp((sh.front_eta[f + 1] - eta_now[k]) / d, 0.0, 1.0);
    sh.front_gamma[f].add(static_cast<int>(k), 0.5 * (2 - t0 - t1));
    sh.front_gamma[f].add(static_cast<int>(k + 1), 0.5 * (t0 + t1));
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
