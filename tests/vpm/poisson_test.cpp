// FFT Poisson solver (src/flapsim/vpm/poisson.hpp):
//  - on small grids it equals the direct summation of the regularised Green's function (and of
//    its gradient for the velocity) to round-off, for unbounded, mixed and periodic axes: this
//    checks the domain doubling, the folded Green's spectra, the skipped FFT lines and the signs;
//  - on the closed-form fields of validation/poisson_fields.hpp it converges at the order the
//    cases poisson-blob and poisson-column require (validation/poisson_convergence.hpp);
//  - it is deterministic.
#include "flapsim/vpm/poisson.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flapsim/validation/poisson_convergence.hpp"
#include "flapsim/vpm/green.hpp"

namespace flapsim::vpm {
namespace {

using namespace flapsim::validation;

// Direct evaluation of psi = G * omega (ncomp = 1: phi = -G * f) and u = grad G x omega on a
// small grid: sum over sources and over the Fourier modes of the periodic axes (symmetric set,
// half weight at the Nyquist mode, which the solver's real transforms keep as a cosine).
struct Direct {
  const Grid& g;
  std::array<Boundary, 3> bc;
  double eps;
  int ord;
  // Kernel value and gradient for node offset (di, dj, dk).
  void kernel(const int off[3], double& G, Vec3& dG) const {
    G = 0.0;
    dG.setZero();
    int du = 0;
    double r2 = 0.0, w = 1.0;
    for (int d = 0; d < 3; ++d)
      if (bc[d] == Boundary::Unbounded) {
        ++du;
        r2 += std::pow(off[d] * g.h, 2);
        w *= g.h;
      } else {
        w /= g.n[d];  // quadrature h over the period L = n h
      }
    const double r = std::sqrt(r2);
    std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int d = 0; d < 3; ++d)
      if (bc[d] == Boundary::Periodic) {
        lo[d] = -(g.n[d] / 2);
        hi[d] = (g.n[d] - 1) / 2 + (g.n[d] % 2 == 0 ? 1 : 0);
      }
    for (int m0 = lo[0]; m0 <= hi[0]; ++m0)
      for (int m1 = lo[1]; m1 <= hi[1]; ++m1)
        for (int m2 = lo[2]; m2 <= hi[2]; ++m2) {
          const int m[3] = {m0, m1, m2};
          double k2 = 0.0, phase = 0.0, wm = w;
          Vec3 kv = Vec3::Zero();
          for (int d = 0; d < 3; ++d)
            if (bc[d] == Boundary::Periodic) {
              const double k = 2 * kPi * m[d] / (g.n[d] * g.h);
              kv[d] = k;
              k2 += k * k;
              phase += k * off[d] * g.h;
              if (g.n[d] % 2 == 0 && std::abs(m[d]) == g.n[d] / 2) wm *= 0.5;
            }
          const GreenSample s = regularised_green(du, r, std::sqrt(k2), eps, ord);
          G += wm * s.g * std::cos(phase);
          for (int d = 0; d < 3; ++d) {
            if (bc[d] == Boundary::Unbounded)
              dG[d] += r > 0 ? wm * s.dg_dr * off[d] * g.h / r * std::cos(phase) : 0.0;
            else if (!(g.n[d] % 2 == 0 && std::abs(m[d]) == g.n[d] / 2))  // odd part of Nyquist: 0
              dG[d] += -wm * kv[d] * s.g * std::sin(phase);
          }
        }
  }
};

Grid small_grid() {
  Grid g;
  g.n = {6, 5, 4};
  g.h = 0.1;
  g.origin = Vec3(0.3, -0.2, 0.1);
  return g;
}

void random_field(VectorField& w, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (auto& c : w.c) {
    c.resize(n);
    for (double& v : c) v = U(rng);
  }
}

void expect_matches_direct(const std::array<Boundary, 3>& bc, GreenKernel kernel,
                           const Grid& g = small_grid()) {
  PoissonOptions o;
  o.bc = bc;
  o.kernel = kernel;
  o.planner = FftPlanner::Estimate;
  PoissonSolver solver(g, o);
  VectorField w;
  random_field(w, g.size(), 7);
  VectorField u = make_vector_field(g), psi = make_vector_field(g);
  ScalarField f{w.c[0]}, phi = make_scalar_field(g);
  solver.velocity(w, u);
  solver.streamfunction(w, psi);
  solver.scalar(f, phi);
  const Direct direct{g, bc, o.eps_over_h * g.h, order(kernel)};
  double scale_u = 0, scale_psi = 0, err_u = 0, err_psi = 0, err_phi = 0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        Vec3 ud = Vec3::Zero(), pd = Vec3::Zero();
        for (int kk = 0; kk < g.n[2]; ++kk)
          for (int jj = 0; jj < g.n[1]; ++jj)
            for (int ii = 0; ii < g.n[0]; ++ii) {
              const int off[3] = {i - ii, j - jj, k - kk};
              double G;
              Vec3 dG;
              direct.kernel(off, G, dG);
              const std::size_t s = g.index(ii, jj, kk);
              const Vec3 ws(w.c[0][s], w.c[1][s], w.c[2][s]);
              pd += G * ws;
              ud += dG.cross(ws);
            }
        const std::size_t t = g.index(i, j, k);
        const Vec3 un(u.c[0][t], u.c[1][t], u.c[2][t]), pn(psi.c[0][t], psi.c[1][t], psi.c[2][t]);
        err_u = std::max(err_u, (un - ud).norm());
        err_psi = std::max(err_psi, (pn - pd).norm());
        err_phi = std::max(err_phi, std::abs(phi.v[t] + pd[0]));
        scale_u = std::max(scale_u, ud.norm());
        scale_psi = std::max(scale_psi, pd.norm());
      }
  // Both sides evaluate the same finite sums; FFT round-off is ~1e-15 of the largest term.
  EXPECT_LT(err_u, 1e-12 * scale_u);
  EXPECT_LT(err_psi, 1e-12 * scale_psi);
  EXPECT_LT(err_phi, 1e-12 * scale_psi);
}

TEST(PoissonSolver, UnboundedEqualsDirectSummation) {
  for (GreenKernel k : {GreenKernel::Hej2, GreenKernel::Hej6})
    expect_matches_direct({Boundary::Unbounded, Boundary::Unbounded, Boundary::Unbounded}, k);
}

TEST(PoissonSolver, PaddedToFftFriendlyLengthsEqualsDirectSummation) {
  // 2n = 22 -> 24 along y: the kernel's samples at offsets 11, 12 lie outside the linear
  // convolution's reach; also with a periodic axis.
  Grid g = small_grid();
  g.n = {5, 11, 4};
  PoissonSolver s(g, PoissonOptions{});
  EXPECT_EQ(s.transform_lengths(), (std::array<int, 3>{10, 24, 8}));
  expect_matches_direct({Boundary::Unbounded, Boundary::Unbounded, Boundary::Unbounded},
                        GreenKernel::Hej6, g);
  expect_matches_direct({Boundary::Periodic, Boundary::Unbounded, Boundary::Unbounded},
                        GreenKernel::Hej4, g);
}

TEST(PoissonSolver, OnePeriodicAxisEqualsDirectSummation) {
  for (int p = 0; p < 3; ++p) {
    std::array<Boundary, 3> bc{Boundary::Unbounded, Boundary::Unbounded, Boundary::Unbounded};
    bc[p] = Boundary::Periodic;
    expect_matches_direct(bc, GreenKernel::Hej4);
  }
}

TEST(PoissonSolver, TwoAndThreePeriodicAxesEqualDirectSummation) {
  expect_matches_direct({Boundary::Periodic, Boundary::Periodic, Boundary::Unbounded},
                        GreenKernel::Hej4);
  expect_matches_direct({Boundary::Unbounded, Boundary::Periodic, Boundary::Periodic},
                        GreenKernel::Hej2);
  expect_matches_direct({Boundary::Periodic, Boundary::Periodic, Boundary::Periodic},
                        GreenKernel::Hej6);
}

TEST(PoissonSolver, FftLengthIsTheSmallestEven7SmoothLengthAtLeast2n) {
  EXPECT_EQ(fft_length(98), 196);  // 2^2 7^2
  EXPECT_EQ(fft_length(37), 80);   // 74 = 2 * 37
  EXPECT_EQ(fft_length(31), 64);   // 62 = 2 * 31
  EXPECT_EQ(fft_length(1), 2);
  EXPECT_EQ(fft_length(11), 24);  // 22 = 2 * 11
  EXPECT_EQ(fft_length(64), 128);
  for (int n = 1; n < 600; ++n) {
    const int m = fft_length(n);
    EXPECT_EQ(m % 2, 0);
    EXPECT_GE(m, 2 * n);
    EXPECT_LE(m, 2 * n + n / 4 + 2);  // 7-smooth numbers are dense (gaps < 12 % here)
  }
}

// The padded solve (fft_length) is the same linear convolution as the exact doubling 2n: on odd
// grids, fully unbounded and mixed, velocity, stream function and scalar agree to round-off.
TEST(PoissonSolver, FftFriendlyPaddingEqualsExactDoubling) {
  struct Case {
    std::array<int, 3> n;
    std::array<Boundary, 3> bc;
  };
  const Boundary U = Boundary::Unbounded, P = Boundary::Periodic;
  const Case cases[] = {{{13, 11, 17}, {U, U, U}},
                        {{37, 9, 31}, {U, P, U}},
                        {{19, 23, 10}, {P, U, P}},
                        {{23, 16, 29}, {U, U, P}}};
  for (const Case& cs : cases) {
    Grid g;
    g.n = cs.n;
    g.h = 0.05;
    PoissonOptions padded, exact;
    padded.bc = exact.bc = cs.bc;
    exact.fft_friendly = false;
    PoissonSolver a(g, padded), b(g, exact);
    bool differs = false;
    for (int d = 0; d < 3; ++d) differs |= a.transform_lengths()[d] != b.transform_lengths()[d];
    EXPECT_TRUE(differs);  // each case pads at least one axis beyond 2n
    VectorField w;
    random_field(w, g.size(), 11);
    ScalarField f{w.c[1]}, fa = make_scalar_field(g), fb = make_scalar_field(g);
    VectorField ua = make_vector_field(g), ub = make_vector_field(g);
    auto max_rel = [](const std::vector<double>& x, const std::vector<double>& y) {
      double d = 0.0, s = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        d = std::max(d, std::abs(x[i] - y[i]));
        s = std::max(s, std::abs(y[i]));
      }
      return d / s;
    };
    // Both evaluate the same finite sums through FFTs of different lengths: round-off, a few
    // 1e-16 times log2(M) per transform relative to the field's maximum.
    constexpr double kTol = 1e-12;
    double err_u = 0.0, err_psi = 0.0;
    a.velocity(w, ua);
    b.velocity(w, ub);
    for (int c = 0; c < 3; ++c) err_u = std::max(err_u, max_rel(ua.c[c], ub.c[c]));
    a.streamfunction(w, ua);
    b.streamfunction(w, ub);
    for (int c = 0; c < 3; ++c) err_psi = std::max(err_psi, max_rel(ua.c[c], ub.c[c]));
    a.scalar(f, fa);
    b.scalar(f, fb);
    const double err_phi = max_rel(fa.v, fb.v);
    std::printf("n %d %d %d: max rel diff u %.2e psi %.2e phi %.2e\n", g.n[0], g.n[1], g.n[2],
                err_u, err_psi, err_phi);
    EXPECT_LT(err_u, kTol);
    EXPECT_LT(err_psi, kTol);
    EXPECT_LT(err_phi, kTol);
  }
}

TEST(PoissonSolver, BytesCountTheBufferAndTheSpectra) {
  Grid g;
  g.n = {32, 20, 12};
  g.h = 0.1;
  PoissonOptions o;
  o.bc[1] = Boundary::Periodic;
  o.threads = 2;
  const PoissonSolver s(g, o);
  const auto M = s.transform_lengths();  // 64 x 20 x 24
  const std::array<double, 3> F{M[0] / 2 + 1.0, M[1] / 2 + 1.0, M[2] / 2 + 1.0};
  // Buffer: 3 components of (M0/2+1) M1 n2 complex values (the padded z planes live only in the
  // per-thread scratch of 3 x 16 columns of M2 values) plus one cache line per plane, rounded up
  // to a 2 MiB page; four folded spectra of F0 F1 F2 doubles.
  const double buffer = 48.0 * F[0] * M[1] * g.n[2];
  const double scratch = 2 * 48.0 * 16 * (M[2] + 4);
  const double spectra = 32.0 * F[0] * F[1] * F[2];
  EXPECT_GE(double(s.bytes()), buffer + spectra);
  EXPECT_LT(double(s.bytes()), buffer + spectra + scratch + 16384 + 2.0 * (1 << 20));
}

TEST(PoissonSolver, IsDeterministic) {
  const Grid g = small_grid();
  VectorField w;
  random_field(w, g.size(), 3);
  PoissonOptions o;
  o.planner = FftPlanner::Estimate;  // deterministic plan choice (Measure: same within a process)
  PoissonSolver a(g, o), b(g, o);
  VectorField ua = make_vector_field(g), ua2 = make_vector_field(g), ub = make_vector_field(g);
  a.velocity(w, ua);
  a.velocity(w, ua2);
  b.velocity(w, ub);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(ua.c[c], ua2.c[c]);  // bit-identical
    EXPECT_EQ(ua.c[c], ub.c[c]);   // a second solver: same plans, same Green's spectra
  }
}

TEST(PoissonSolver, IsIndependentOfTheThreadCount) {
  // Planes and column chunks are processed independently with the same single-threaded plans.
  Grid g;
  g.n = {20, 17, 9};
  g.h = 0.05;
  VectorField w;
  random_field(w, g.size(), 5);
  PoissonOptions o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  o1.bc[1] = o2.bc[1] = Boundary::Periodic;
  PoissonSolver a(g, o1), b(g, o2);
  VectorField ua = make_vector_field(g), ub = make_vector_field(g);
  a.velocity(w, ua);
  b.velocity(w, ub);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(ua.c[c], ub.c[c]);
}

TEST(PoissonSolver, RejectsMisSizedFields) {
  const Grid g = small_grid();
  PoissonSolver s(g, PoissonOptions{});
  VectorField w = make_vector_field(g), u;
  EXPECT_THROW(s.velocity(w, u), std::invalid_argument);
}

// Acceptance (poisson-blob): the fully unbounded solve of the compact C-infinity bump converges
// at the kernel's order between N = 64 and 128 (L2 of the velocity and of psi), as the case
// requires (validation::required_order). Measured: docs/VALIDATION.md, "VPM".
TEST(PoissonSolver, BlobConvergesAtTheKernelOrder) {
  const auto studies = convergence_studies(
      StudyField::BumpBlob,
      {GreenKernel::Hej2, GreenKernel::Hej4, GreenKernel::Hej6, GreenKernel::Hej8}, {32, 64, 128});
  for (const Study& s : studies) {
    const GreenKernel kernel = s.kernel;
    for (const auto& p : s.points)
      std::printf("%s n %d: u max %.3e l2 %.3e, psi l2 %.3e\n", to_string(kernel), p.n, p.u.max_rel,
                  p.u.l2_rel, p.psi.l2_rel);
    EXPECT_GE(s.order_u_l2, required_order(kernel)) << to_string(kernel);
    EXPECT_GE(s.order_psi_l2, required_order(kernel)) << to_string(kernel);
    EXPECT_LT(s.points[2].u.l2_rel, s.points[1].u.l2_rel);
    EXPECT_LT(s.points[1].u.l2_rel, s.points[0].u.l2_rel);
  }
}

// Acceptance (poisson-column): a straight column with a compact C-infinity core, unbounded in
// x, y and periodic in z, against its closed-form velocity; same required orders.
TEST(PoissonSolver, PeriodicColumnConvergesAtTheKernelOrder) {
  const auto studies = convergence_studies(
      StudyField::Column, {GreenKernel::Hej2, GreenKernel::Hej4, GreenKernel::Hej6}, {32, 64, 128});
  for (const Study& s : studies) {
    const GreenKernel kernel = s.kernel;
    for (const auto& p : s.points)
      std::printf("%s n %d: u max %.3e l2 %.3e\n", to_string(kernel), p.n, p.u.max_rel, p.u.l2_rel);
    EXPECT_GE(s.order_u_l2, required_order(kernel)) << to_string(kernel);
  }
}

}  // namespace
}  // namespace flapsim::vpm
