// Finite differences: fourth-order convergence, div(curl) = 0 to round-off with the boundary
// closures, exact stretching of a linear field, filter transfer function.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flapsim/vpm/stencil.hpp"

using namespace flapsim;
using namespace flapsim::vpm;

namespace {

Grid cube(int n, double L) {
  Grid g;
  g.n = {n, n, n};
  g.h = L / n;
  g.origin = Vec3::Zero();
  return g;
}

// Max error of D1 and of the Laplacian on periodic sin fields.
std::pair<double, double> errors(int n) {
  const double L = 2 * kPi;
  const Grid g = cube(n, L);
  Stencils st(g, {true, true, true});
  VectorField u = make_vector_field(g), w = make_vector_field(g), rhs;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 x = g.node(i, j, k);
        const std::size_t id = g.index(i, j, k);
        u.c[0][id] = std::sin(x[1]);         // du_x/dy = cos y
        w.c[0][id] = std::sin(x[0] + x[2]);  // lap = -2 sin
      }
  // rhs_x = (w . grad) u_x + nu lap w_x = w_y cos y (= 0: w_y = 0) + lap w_x
  st.stretching_diffusion(u, w, 1.0, rhs);
  double e_lap = 0, e_d1 = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 x = g.node(i, j, k);
        e_lap = std::max(e_lap, std::fabs(rhs.c[0][g.index(i, j, k)] + 2 * std::sin(x[0] + x[2])));
        const Mat3 G = st.gradient_at(u, i, j, k);
        e_d1 = std::max(e_d1, std::fabs(G(0, 1) - std::cos(x[1])));
      }
  return {e_d1, e_lap};
}

}  // namespace

TEST(Stencils, FourthOrderConvergence) {
  const auto [d1a, lapa] = errors(16);
  const auto [d1b, lapb] = errors(32);
  // Fourth-order stencils: the observed order between n = 16 and 32 is 4 up to the
  // asymptotic constant; 3.8 leaves room for the pre-asymptotic part.
  EXPECT_GE(std::log2(d1a / d1b), 3.8);
  EXPECT_GE(std::log2(lapa / lapb), 3.8);
}

TEST(Stencils, DivergenceOfCurlIsRoundOffIncludingBoundaryClosures) {
  Grid g = cube(12, 1.0);
  g.n = {12, 10, 9};
  for (std::array<bool, 3> per :
       {std::array<bool, 3>{false, false, false}, std::array<bool, 3>{false, true, false}}) {
    Stencils st(g, per);
    VectorField u = make_vector_field(g), w;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> d(-1, 1);
    for (auto& c : u.c)
      for (double& v : c) v = d(rng);  // arbitrary (rough) field
    st.curl(u, w);
    double wmax = 0;
    for (auto& c : w.c)
      for (double v : c) wmax = std::max(wmax, std::fabs(v));
    // Round-off: a few ulps of the terms, |w| ~ 1/h, compared with max|w|/h.
    EXPECT_LT(st.max_divergence(w), 1e-13 * wmax / g.h);
    EXPECT_GT(wmax, 1.0);
  }
}

TEST(Stencils, StretchingOfALinearFieldIsExact) {
  const Grid g = cube(10, 1.0);
  Stencils st(g, {false, false, false});
  Mat3 A;
  A << 0.1, 0.4, -0.2, 0.3, -0.5, 0.7, 0.2, 0.6, 0.4;
  const Vec3 w0(0.3, -1.2, 0.8);
  VectorField u = make_vector_field(g), w = make_vector_field(g), rhs;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        const Vec3 uu = A * g.node(i, j, k);
        for (int c = 0; c < 3; ++c) {
          u.c[c][g.index(i, j, k)] = uu[c];
          w.c[c][g.index(i, j, k)] = w0[c];
        }
      }
  const double gmax = st.stretching_diffusion(u, w, 0.0, rhs);
  EXPECT_NEAR(gmax, A.norm(), 1e-12);
  const Vec3 expect = A * w0;  // (w . grad) u = A w
  for (std::size_t id = 0; id < g.size(); ++id)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rhs.c[c][id], expect[c], 1e-12);  // incl. edges
}

TEST(Stencils, FilterTransferFunction) {
  const int n = 16;
  const Grid g = cube(n, 1.0);
  Stencils st(g, {true, true, true});
  for (int m : {1, 4, 8}) {
    VectorField f = make_vector_field(g);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) f.c[1][g.index(i, j, k)] = std::cos(2 * kPi * m * i / n);
    std::vector<double> scratch;
    const double sigma = 0.5;
    st.filter4(f, sigma, scratch);
    const double kh = 2 * kPi * m / n;
    const double expect = 1 - sigma * std::pow(std::sin(kh / 2), 4);
    EXPECT_NEAR(f.c[1][g.index(0, 3, 5)], expect, 1e-14) << "mode " << m;
  }
}
