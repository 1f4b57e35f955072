// The shed sheet closes the vortex loops (appendix B): with a circulation prescribed in time and
// the point distribution changed every step (count and placement), the bound line plus all the
// shed vorticity integrate to zero and have zero flux through any closed box (div omega = 0).
#include "flapsim/liftingline/sheet.hpp"

#include <cmath>
#include <random>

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

}  // namespace
}  // namespace flapsim::liftingline
