// Reprojection (paper section 2.2, every 20 steps): afterwards max|div omega| is at round-off
// relative to max|omega|/h, the gradient part added to a ring is removed and the ring kept.
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/vpm/reproject.hpp"
#include "flapsim/vpm/solver.hpp"
#include "flapsim/vpm/vortex_flows.hpp"

using namespace flapsim;
using namespace flapsim::vpm;

namespace {

struct Case {
  VpmOptions opt;
  VectorField ring, polluted;
};

Case make_case(int n) {
  Case c;
  c.opt.grid.n = {n, n, n};
  c.opt.grid.h = 3.2 / n;
  c.opt.grid.origin = Vec3(-1.6, -1.6, -1.6);
  c.opt.drop_threshold = 0.0;  // keep every node: the test is about the projection itself
  RingSpec rs;
  rs.R = 1.0;
  rs.a = 0.25;
  c.ring = gaussian_ring(c.opt.grid, rs);
  // Add grad f, f = A exp(-|x - x0|^2 / b^2): a purely divergent (curl-free) pollution.
  c.polluted = c.ring;
  const Vec3 x0(0.3, -0.2, 0.1);
  const double b = 0.3, A = 0.25 * 5.09 * b;  // |grad f| peaks at 0.21 max|omega_ring|
  const Grid& g = c.opt.grid;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 d = g.node(i, j, k) - x0;
        const Vec3 gf = -2.0 * A / (b * b) * std::exp(-d.squaredNorm() / (b * b)) * d;
        for (int q = 0; q < 3; ++q) c.polluted.c[q][g.index(i, j, k)] += gf[q];
      }
  return c;
}

double max_abs(const VectorField& f) {
  double m = 0;
  for (std::size_t i = 0; i < f.c[0].size(); ++i)
    m = std::max(m,
                 std::sqrt(f.c[0][i] * f.c[0][i] + f.c[1][i] * f.c[1][i] + f.c[2][i] * f.c[2][i]));
  return m;
}

double max_diff(const VectorField& a, const VectorField& b) {
  double m = 0;
  for (int q = 0; q < 3; ++q)
    for (std::size_t i = 0; i < a.c[q].size(); ++i)
      m = std::max(m, std::fabs(a.c[q][i] - b.c[q][i]));
  return m;
}

}  // namespace

TEST(Reprojection, DivergenceDropsToRoundOff) {
  Case c = make_case(40);
  VpmSolver s(c.opt);
  s.add_vorticity_field(c.polluted);
  const double h = c.opt.grid.h;
  const auto& d0 = s.diagnostics();
  const double before = d0.max_div_vorticity / (d0.max_vorticity / h);
  s.reproject_now();
  const auto& d1 = s.diagnostics();
  const double after = d1.max_div_vorticity / (d1.max_vorticity / h);
  EXPECT_GT(before, 0.05);  // the pollution is strongly divergent
  // Round-off: div_h curl_h = 0 exactly in exact arithmetic; in doubles each node sums ~60
  // products of order max|omega|/h, so 1e-13 is a few hundred ulps.
  EXPECT_LT(after, 1e-13) << "before " << before;
}

TEST(Reprojection, RemovesTheGradientPartAndKeepsTheRing) {
  Case c = make_case(40);
  VpmSolver s(c.opt);
  s.add_vorticity_field(c.polluted);
  s.reproject_now();
  const VectorField& w = s.vorticity();
  const double wmax = max_abs(c.ring);
  const double err_before = max_diff(c.polluted, c.ring) / wmax;
  const double err_after = max_diff(w, c.ring) / wmax;
  // The pollution is 21% of max|omega|; after projection what remains (measured 1.8%, i.e.
  // 8% of the pollution) is the discretisation error of a ring at a/h = 3.1 (curl_h's O((kh)^4)
  // and the regularised Green's function's smoothing after two defect corrections) plus what
  // the discrete Biot-Savart leaves of the gradient part. The claim checked: more than 85% of
  // the curl-free pollution is removed.
  EXPECT_GT(err_before, 0.2);
  EXPECT_LT(err_after, 0.15 * err_before) << "before " << err_before;
}

TEST(Reprojection, GradientVariantLeavesGridScaleDivergence) {
  // The comparison variant does not reach round-off: documents why Curl is the default.
  Case c = make_case(40);
  VpmOptions o = c.opt;
  o.reprojection = ReprojectionMethod::Gradient;
  VpmSolver s(o);
  s.add_vorticity_field(c.polluted);
  const double before = s.diagnostics().max_div_vorticity;
  s.reproject_now();
  const double after = s.diagnostics().max_div_vorticity;
  EXPECT_LT(after, 0.5 * before);  // it does reduce the (smooth) divergence ...
  EXPECT_GT(after / (s.diagnostics().max_vorticity / o.grid.h), 1e-8);  // ... but not to round-off
}
