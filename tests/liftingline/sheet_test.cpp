// The shed sheet closes the vortex loops (appendix B): with a circulation prescribed in time and
// the point distribution changed every step (count and placement), the bound line plus all the
// shed vorticity integrate to zero and have zero flux through any closed box (div omega = 0).
// And the sheet does not depend on the discretisation: a steady line whose points are
// re-distributed every step keeps its lattice (trailing filaments at the same arc fractions)
// and sheds almost no spanwise vorticity.
#include "flapsim/liftingline/sheet.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "flapsim/liftingline/planform.hpp"

namespace flapsim::liftingline {
namespace {

struct Filament {
  Vec3 a, b;
  double c;
};

// Net circulation leaving a box through its surface: sum over filaments that cross it.
double box_flux(const std::vector<Filament>& f, const Vec3& lo, const Vec3& hi) {
  auto in = [&](const Vec3& x) {
    return (x.array() > lo.array()).all() && (x.array() < hi.array()).all();
  };
  double s = 0;
  for (const Filament& e : f) {
    const bool ia = in(e.a), ib = in(e.b);
    if (ia && !ib) s += e.c;
    if (!ia && ib) s -= e.c;
  }
  return s;
}

struct SheetRun {
  std::vector<Filament> shed;   // all shed filaments, moved with the fluid
  std::vector<Filament> bound;  // current bound line
  Vec3 shed_alpha = Vec3::Zero(), bound_alpha = Vec3::Zero();
};

// A heaving straight wing, Gamma(y, t) = G0 (1 + 0.5 sin(3t)) sqrt(1 - (2y/b)^2) + 0.2 G0 y/b
// (non-zero at the tips), uniform fluid velocity u, points redistributed randomly every step.
SheetRun run(int steps, bool remap, unsigned seed) {
  const double b = 1.0, G0 = 0.7, dt = 0.02, spacing = 0.03;
  const Vec3 u(-1.0, 0.1, 0.05);
  std::mt19937 rng(seed);
  SheetRun r;
  BackEdge back;
  for (int n = 0; n <= steps; ++n) {
    const double t = n * dt;
    std::vector<double> y = cosine_stations(b, 12);
    if (remap) {
      std::uniform_int_distribution<int> cnt(4, 30);
      std::uniform_real_distribution<double> uni(-0.5 * b, 0.5 * b);
      y = {-0.5 * b, 0.5 * b};
      const int m = cnt(rng);
      for (int q = 0; q < m; ++q) y.push_back(uni(rng));
      std::sort(y.begin(), y.end());
      y.erase(std::unique(y.begin(), y.end(), [](double p, double q) { return q - p < 1e-6; }),
              y.end());
    }
    const Vec3 centre(0, 0, 0.1 * std::sin(2 * t));
    const Vec3 v(0, 0, 0.2 * std::cos(2 * t));
    LineGeometry g = straight_wing(
        y, [](double) { return 0.1; }, 0.05, centre, v);
    std::vector<double> gamma(g.size());
    for (std::size_t k = 0; k < g.size(); ++k) {
      const double e = 2 * y[k] / b;
      gamma[k] = G0 * (1 + 0.5 * std::sin(3 * t)) * std::sqrt(std::max(0.0, 1 - e * e)) +
                 0.2 * G0 * y[k] / b;
    }
    if (n == 0) {
      for (const auto& p : g) back.x.push_back(p.x + dt * (u - p.v));
      back.eta = arc_fraction(g);
      back.panel_eta = front_nodes(g, spacing);
      back.panel_gamma.assign(back.panel_eta.size() - 1, 0.0);
    }
    const Sheet s = build_sheet(g, back, spacing);
    for (Filament& f : r.shed) {  // the earlier wake moves with the fluid
      f.a += dt * u;
      f.b += dt * u;
    }
    r.bound.clear();
    r.bound_alpha.setZero();
    for (const Element& e : s.elements) {
      const Filament f{e.a, e.b, e.strength(gamma)};
      if (e.bound) {
        r.bound.push_back(f);
        r.bound_alpha += f.c * (f.b - f.a);
      } else {
        r.shed.push_back(f);
        r.shed_alpha += f.c * (f.b - f.a);
      }
    }
    // Next back edge: these points moved with the fluid, and these front panels.
    back.x.clear();
    for (const auto& p : g) back.x.push_back(p.x + dt * u);
    back.eta = arc_fraction(g);
    back.panel_eta = s.front_eta;
    back.panel_gamma.clear();
    for (const Affine& a : s.front_gamma) back.panel_gamma.push_back(a(gamma));
  }
  return r;
}

TEST(Sheet, BoundPlusShedIntegratesToZero) {
  for (bool remap : {false, true}) {
    const SheetRun r = run(40, remap, 7);
    // Each term is O(G0 b) ~ 0.7 m^3/s per step; the sum cancels to round-off.
    EXPECT_LT((r.shed_alpha + r.bound_alpha).norm(), 1e-12) << "remap " << remap;
    EXPECT_GT(r.bound_alpha.norm(), 0.3);  // not trivially zero
  }
}

TEST(Sheet, BoundPlusShedIsDivergenceFree) {
  for (bool remap : {false, true}) {
    SheetRun r = run(40, remap, 11);
    std::vector<Filament> all = r.shed;
    all.insert(all.end(), r.bound.begin(), r.bound.end());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(-1.0, 0.2), uy(-0.7, 0.7), uz(-0.2, 0.2);
    double worst = 0, open = 0;
    for (int q = 0; q < 300; ++q) {
      Vec3 p(ux(rng), uy(rng), uz(rng)), s(ux(rng), uy(rng), uz(rng));
      const Vec3 lo = p.cwiseMin(s), hi = p.cwiseMax(s);
      worst = std::max(worst, std::abs(box_flux(all, lo, hi)));
      open = std::max(open, std::abs(box_flux(r.bound, lo, hi)));
    }
    // Circulations are O(0.1-1) m^2/s: a closed set gives round-off, the open bound line alone
    // must give O(Gamma) (shows the check can fail).
    EXPECT_LT(worst, 1e-12) << "remap " << remap;
    EXPECT_GT(open, 0.05);
  }
}

TEST(Sheet, ElementsNoLongerThanSpacingAndSameCountForFixedPoints) {
  const SheetRun a = run(3, false, 1), b = run(3, false, 2);
  EXPECT_EQ(a.shed.size(), b.shed.size());
  for (const Filament& f : a.bound) EXPECT_LE((f.b - f.a).norm(), 0.03 + 1e-12);
}

// Stations of a cosine-spaced line (n intervals) with the angle parameter jittered by +-jitter
// of a spacing (ends kept): the re-distribution of the `ll-remap` cases.
std::vector<double> jittered_cosine(double b, int n, double jitter, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<double> y(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double j = (k == 0 || k == n) ? 0.0 : u(rng);
    y[k] = -0.5 * b * std::cos(kPi * (k + j) / n);
  }
  return y;
}

double theta_of(double eta) { return std::acos(std::clamp(1 - 2 * eta, -1.0, 1.0)); }

struct SteadyRun {
  double max_spanwise = 0;      // largest |strength| of a shed spanwise element, m^2/s
  double max_dtheta = 0;        // largest point interval in theta = acos(1 - 2 eta), rad
  double max_trailing_off = 0;  // largest distance of a trailing filament from a station, m
  bool same_lattice = true;     // front panel nodes equal every step, and no extra lattice node
  std::size_t counts = 0;       // number of distinct point counts seen
};

// A steady straight wing (b = 1, spacing b/64) with Gamma = gamma(theta) prescribed at the
// points, re-distributed every step (28-36 cosine intervals, jitter +-0.35 spacing).
template <class F>
SteadyRun steady_redistributed(F gamma_of_theta, int steps) {
  const double b = 1.0, spacing = b / 64, dt = 0.02;
  const Vec3 u(-1.0, 0.0, 0.0);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> cnt(28, 36);
  SteadyRun r;
  BackEdge back;
  std::vector<double> eta0;
  std::vector<std::size_t> seen;
  for (int n = 0; n <= steps; ++n) {
    const std::vector<double> y = jittered_cosine(b, cnt(rng), 0.35, rng);
    if (std::find(seen.begin(), seen.end(), y.size()) == seen.end()) seen.push_back(y.size());
    const LineGeometry g = straight_wing(
        y, [](double) { return 0.1; }, 0.05, Vec3::Zero(), Vec3::Zero());
    const std::vector<double> eta = arc_fraction(g);
    std::vector<double> gamma(g.size());
    for (std::size_t k = 0; k < g.size(); ++k) {
      gamma[k] = gamma_of_theta(theta_of(eta[k]));
      if (k > 0) r.max_dtheta = std::max(r.max_dtheta, theta_of(eta[k]) - theta_of(eta[k - 1]));
    }
    if (n == 0) {  // start in steady state: the back panels are this line's own panels
      for (const auto& p : g) back.x.push_back(p.x + dt * u);
      back.eta = eta;
      back.panel_eta = front_nodes(g, spacing);
      back.panel_gamma.assign(back.panel_eta.size() - 1, 0.0);
      const Sheet s0 = build_sheet(g, back, spacing);
      back.panel_gamma.clear();
      for (const Affine& a : s0.front_gamma) back.panel_gamma.push_back(a(gamma));
      eta0 = s0.front_eta;
      continue;
    }
    const Sheet s = build_sheet(g, back, spacing);
    r.same_lattice = r.same_lattice && s.front_eta == eta0 && s.nodes == eta0.size();
    for (const Element& e : s.elements) {
      if (e.bound) continue;
      const Vec3 d = e.b - e.a;
      if (std::abs(d.y()) > std::abs(d.x())) {  // spanwise
        r.max_spanwise = std::max(r.max_spanwise, std::abs(e.strength(gamma)));
      } else {  // trailing: should sit at a station y = -b/2 + q b/64
        const double q = (e.a.y() + 0.5 * b) / spacing;
        r.max_trailing_off = std::max(r.max_trailing_off, std::abs(q - std::round(q)) * spacing);
      }
    }
    back.x.clear();
    for (const auto& p : g) back.x.push_back(p.x + dt * u);
    back.eta = eta;
    back.panel_eta = s.front_eta;
    back.panel_gamma.clear();
    for (const Affine& a : s.front_gamma) back.panel_gamma.push_back(a(gamma));
  }
  r.counts = seen.size();
  return r;
}

TEST(Sheet, RedistributedSteadyLineKeepsItsLattice) {
  const SteadyRun r = steady_redistributed([](double th) { return 0.7 * std::sin(th); }, 30);
  EXPECT_GE(r.counts, 5u);  // the point count did change
  EXPECT_TRUE(r.same_lattice);
  EXPECT_LT(r.max_trailing_off, 1e-12);
}

TEST(Sheet, RedistributedLineWithQuadraticGammaShedsNothing) {
  // The reconstruction (cubic Hermite in theta, three-point parabola slopes) is exact for a
  // circulation quadratic in theta, whatever the points: the panel values do not change, and
  // the spanwise elements carry round-off only (terms ~0.5 m^2/s).
  const SteadyRun r =
      steady_redistributed([](double th) { return 0.3 + 0.5 * th - 0.12 * th * th; }, 20);
  EXPECT_LT(r.max_spanwise, 1e-12);
}

TEST(Sheet, RedistributedEllipticLineShedsLittleSpanwiseVorticity) {
  // Elliptic Gamma = G0 sin(theta), steady; the points change every step. A spanwise element
  // carries G_new - G_old, the difference of two reconstructions' panel means, each within the
  // interpolation error e of the scheme: slope errors |G'''| h_l h_r / 6 <= |G'''| D^2 / 3
  // (D the largest theta interval) times max|Hermite slope basis| = 4/27 D, at both ends, plus
  // the exact-slope error D^4/384 |G''''|: e <= (8/81 D^3 + D^4/384) G0, and
  // |G_new - G_old| <= 2 e (~1.4e-3 G0 here). The piecewise-linear reconstruction on
  // point-interval panels that this replaced shed up to 5.7e-2 G0 in this run (now: 2.4e-5).
  const double G0 = 0.7;
  const SteadyRun r = steady_redistributed([&](double th) { return G0 * std::sin(th); }, 30);
  const double D = r.max_dtheta;
  const double bound = 2 * (8.0 / 81.0 * D * D * D + D * D * D * D / 384) * G0;
  EXPECT_LT(r.max_spanwise, bound) << "D = " << D;
  EXPECT_GT(r.max_spanwise, 0.0);
  RecordProperty("max_spanwise_over_G0", std::to_string(r.max_spanwise / G0));
  RecordProperty("bound_over_G0", std::to_string(bound / G0));
}

}  // namespace
}  // namespace flapsim::liftingline
