// Particle <-> mesh interpolation: moment (polynomial) exactness of M4' and M6', P2M
// conservation, periodic wrap, and thread-count independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "flapsim/vpm/interp.hpp"

using namespace flapsim;
using namespace flapsim::vpm;

namespace {

Grid make_grid(int n, double h) {
  Grid g;
  g.origin = Vec3(-0.3, 0.1, 0.7);
  g.h = h;
  g.n = {n, n + 2, n + 4};
  return g;
}

// sum_i W(s - i) (s - i)^m over the stencil.
double moment(Kernel k, double s, int m) {
  const Stencil1 st = stencil1(k, s);
  double sum = 0.0;
  for (int a = 0; a < kernel_support(k); ++a) sum += st.w[a] * std::pow(st.i0 + a - s, m);
  return sum;
}

}  // namespace

TEST(Kernels, ReproduceMomentsUpToTheirOrder) {
  // M4' reproduces polynomials of degree <= 2, M6' of degree <= 3: the discrete moments are 1
  // for m = 0 and 0 for 1 <= m <= order, to round-off (1e-13 on numbers of order 1).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int t = 0; t < 200; ++t) {
    const double s = u(rng);
    for (int m = 0; m <= 2; ++m) EXPECT_NEAR(moment(Kernel::M4p, s, m), m == 0 ? 1.0 : 0.0, 1e-13);
    for (int m = 0; m <= 3; ++m) EXPECT_NEAR(moment(Kernel::M6p, s, m), m == 0 ? 1.0 : 0.0, 1e-13);
  }
  // ... and not beyond (the check above could not fail if the kernels were exact everywhere):
  EXPECT_GT(std::fabs(moment(Kernel::M4p, 0.3, 3)), 1e-3);
  EXPECT_GT(std::fabs(moment(Kernel::M6p, 0.3, 5)), 1e-3);
}

TEST(Kernels, AreInterpolating) {
  for (Kernel k : {Kernel::M4p, Kernel::M6p}) {
    const Stencil1 st = stencil1(k, 4.0);
    for (int a = 0; a < kernel_support(k); ++a)
      EXPECT_NEAR(st.w[a], st.i0 + a == 4 ? 1.0 : 0.0, 1e-15);
  }
}

TEST(Interpolator, M2pReproducesPolynomialsOfTheKernelOrder) {
  const Grid g = make_grid(12, 0.1);
  for (Kernel k : {Kernel::M4p, Kernel::M6p}) {
    const int deg = k == Kernel::M4p ? 2 : 3;
    auto f = [deg](const Vec3& x) {
      double v = 1.0 + 0.5 * x[0] - 0.3 * x[1] + 0.2 * x[2] + x[0] * x[1] - 0.7 * x[2] * x[2];
      if (deg == 3) v += 0.9 * x[0] * x[1] * x[2] - 0.4 * x[1] * x[1] * x[1];
      return v;
    };
    std::vector<double> field(g.size());
    for (int kk = 0; kk < g.n[2]; ++kk)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) field[g.index(i, j, kk)] = f(g.node(i, j, kk));
    Interpolator ip(g, {false, false, false}, k);
    std::mt19937 rng(3);
    std::vector<double> xs[3];
    for (int t = 0; t < 100; ++t)
      for (int a = 0; a < 3; ++a) {
        std::uniform_real_distribution<double> u(g.origin[a] + 3 * g.h,
                                                 g.origin[a] + (g.n[a] - 4) * g.h);
        xs[a].push_back(u(rng));
      }
    std::vector<double> out(100);
    ip.m2p({field.data()}, {xs[0].data(), xs[1].data(), xs[2].data()}, 100, {out.data()});
    for (int t = 0; t < 100; ++t)
      EXPECT_NEAR(out[t], f(Vec3(xs[0][t], xs[1][t], xs[2][t])), 1e-12) << "kernel " << int(k);
  }
}

TEST(Interpolator, P2mConservesMomentsOfTheKernelOrder) {
  // Total strength, first and second moments of the deposited field equal the particles' ones.
  const Grid g = make_grid(16, 0.05);
  Interpolator ip(g, {false, false, false}, Kernel::M4p);
  Particles p;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < 50; ++t) {
    std::array<double, 3> x;
    for (int a = 0; a < 3; ++a) x[a] = g.origin[a] + g.h * (3 + (g.n[a] - 7) * u(rng));
    p.push(x, {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}, 1e-4);
  }
  VectorField w;
  ip.p2m(p, w);
  const double dv = g.h * g.h * g.h;
  for (int c = 0; c < 3; ++c) {
    double m0 = 0, m1 = 0, m2 = 0, p0 = 0, p1 = 0, p2 = 0;
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          const Vec3 x = g.node(i, j, k);
          const double v = w.c[c][g.index(i, j, k)] * dv;
          m0 += v;
          m1 += v * x[0];
          m2 += v * x[1] * x[2];
        }
    for (std::size_t q = 0; q < p.size(); ++q) {
      p0 += p.alpha[c][q];
      p1 += p.alpha[c][q] * p.x[0][q];
      p2 += p.alpha[c][q] * p.x[1][q] * p.x[2][q];
    }
    EXPECT_NEAR(m0, p0, 1e-13);
    EXPECT_NEAR(m1, p1, 1e-13);
    EXPECT_NEAR(m2, p2, 1e-13);
  }
}

TEST(Interpolator, PeriodicAxisWrapsContributions) {
  Grid g = make_grid(8, 0.1);
  g.n = {8, 8, 8};
  Interpolator ip(g, {false, false, true}, Kernel::M6p);
  Particles p;
  // A particle just below the top of the period: its z stencil wraps to the first nodes.
  p.push({g.origin[0] + 4.3 * g.h, g.origin[1] + 4.1 * g.h, g.origin[2] + 7.6 * g.h}, {0, 0, 1.0},
         1e-3);
  VectorField w;
  ip.p2m(p, w);
  double total = 0, low = 0;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        total += w.c[2][g.index(i, j, k)];
        if (k <= 2) low += std::fabs(w.c[2][g.index(i, j, k)]);
      }
  EXPECT_NEAR(total * std::pow(g.h, 3), 1.0, 1e-13);
  EXPECT_GT(low, 0.0);
  EXPECT_NEAR(ip.wrap(2, g.origin[2] + 8.25 * g.h), g.origin[2] + 0.25 * g.h, 1e-14);
}

TEST(Interpolator, P2mIsBitIdenticalAcrossThreadCounts) {
  const Grid g = make_grid(24, 0.05);
  Particles p;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < 20000; ++t) {
    std::array<double, 3> x;
    for (int a = 0; a < 3; ++a) x[a] = g.origin[a] + g.h * (2 + (g.n[a] - 5) * u(rng));
    p.push(x, {u(rng), u(rng), u(rng)}, 1e-4);
  }
  Interpolator ip(g, {false, false, false}, Kernel::M4p);
  VectorField w1, w2;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  ip.p2m(p, w1);
  omp_set_num_threads(2);
  ip.p2m(p, w2);
  omp_set_num_threads(saved);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(w1.c[c], w2.c[c]);
}

TEST(Interpolator, P2mOfAFewParticlesTouchesOnlyTheirStencils) {
  // Two particles: the clearing and unpacking cover only the rows their stencils touch, so a
  // field holding other values must come back as exactly the tensor-product sum (accumulate
  // = false: zero elsewhere) or the old values plus it (accumulate = true). Tolerance: sums
  // of two terms of order 1/h^3, 1e-14 relative.
  const Grid g = make_grid(20, 0.05);
  Particles p;
  p.push({g.origin[0] + 5.3 * g.h, g.origin[1] + 7.6 * g.h, g.origin[2] + 4.2 * g.h}, {1, -2, 3},
         1e-4);
  p.push({g.origin[0] + 12.1 * g.h, g.origin[1] + 9.9 * g.h, g.origin[2] + 15.5 * g.h},
         {0.5, 0.25, -1}, 1e-4);
  Interpolator ip(g, {false, false, false}, Kernel::M4p);
  VectorField ref = make_vector_field(g);
  const double inv_h3 = 1.0 / std::pow(g.h, 3);
  for (std::size_t q = 0; q < p.size(); ++q) {
    Stencil1 s[3];
    for (int a = 0; a < 3; ++a) s[a] = stencil1(Kernel::M4p, (p.x[a][q] - g.origin[a]) / g.h);
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          const std::size_t id = g.index(s[0].i0 + i, s[1].i0 + j, s[2].i0 + k);
          const double w = s[0].w[i] * s[1].w[j] * s[2].w[k] * inv_h3;
          for (int c = 0; c < 3; ++c) ref.c[c][id] += w * p.alpha[c][q];
        }
  }
  VectorField w = make_vector_field(g), acc = make_vector_field(g);
  for (int c = 0; c < 3; ++c)
    for (std::size_t id = 0; id < g.size(); ++id) w.c[c][id] = acc.c[c][id] = 7.0 + c;
  ip.p2m(p, w);
  ip.p2m(p, acc, true);
  const double scale = 3.0 * inv_h3;
  for (int c = 0; c < 3; ++c)
    for (std::size_t id = 0; id < g.size(); ++id) {
      ASSERT_NEAR(w.c[c][id], ref.c[c][id], 1e-14 * scale) << "node " << id;
      ASSERT_NEAR(acc.c[c][id], 7.0 + c + ref.c[c][id], 1e-14 * scale) << "node " << id;
    }
}

TEST(Interpolator, P2mDoesNotDependOnTheParticleOrderBeyondRoundOff) {
  // Particles in node order (as after remeshing: no permutation) and the same particles in
  // reverse order (sorted by z block first) give the same field up to the order of the sums:
  // 1e-13 of the largest value (a few hundred terms of mixed sign per node).
  const Grid g = make_grid(16, 0.05);
  Particles fwd, rev;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int k = 2; k < g.n[2] - 3; ++k)
    for (int j = 2; j < g.n[1] - 3; ++j)
      for (int i = 2; i < g.n[0] - 3; ++i) {
        const Vec3 x = g.node(i, j, k);
        fwd.push({x[0] + u(rng) * g.h, x[1] + u(rng) * g.h, x[2] + u(rng) * g.h},
                 {u(rng), u(rng), u(rng)}, 1e-4);
      }
  for (std::size_t q = fwd.size(); q-- > 0;)
    rev.push({fwd.x[0][q], fwd.x[1][q], fwd.x[2][q]},
             {fwd.alpha[0][q], fwd.alpha[1][q], fwd.alpha[2][q]}, 1e-4);
  Interpolator ip(g, {false, false, false}, Kernel::M4p);
  VectorField a, b;
  ip.p2m(fwd, a);
  ip.p2m(rev, b);
  double mx = 0;
  for (int c = 0; c < 3; ++c)
    for (double v : a.c[c]) mx = std::max(mx, std::abs(v));
  for (int c = 0; c < 3; ++c)
    for (std::size_t id = 0; id < g.size(); ++id) ASSERT_NEAR(a.c[c][id], b.c[c][id], 1e-13 * mx);
}
