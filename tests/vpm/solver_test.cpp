// VpmSolver API: bound vorticity (induces velocity, is not advected, lasts one step), sampling
// with/without it, free stream, CFL reporting, errors naming the step, determinism.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>

#include "flapsim/core/error.hpp"
#include "flapsim/validation/vortex_flows.hpp"
#include "flapsim/vpm/solver.hpp"

using namespace flapsim;
using namespace flapsim::vpm;
using namespace flapsim::validation;

namespace {

VpmOptions small_box(int n = 24) {
  VpmOptions o;
  o.grid.n = {n, n, n};
  o.grid.h = 3.0 / n;
  o.grid.origin = Vec3(-1.5, -1.5, -1.5);
  o.u_inf = Vec3(-0.3, 0.0, 0.1);
  return o;
}

RingSpec ring() {
  RingSpec r;
  r.R = 0.8;
  r.a = 0.3;
  return r;
}

}  // namespace

TEST(VpmSolver, EmptyFlowSamplesTheFreeStream) {
  VpmSolver s(small_box());
  std::vector<Vec3> u;
  s.sample_velocity({Vec3(0.1, 0.2, -0.3)}, u);
  EXPECT_EQ(u[0], Vec3(-0.3, 0.0, 0.1));
}

TEST(VpmSolver, BoundVorticityInducesVelocityForOneStepAndIsNotAdvected) {
  VpmSolver s(small_box());
  // A bound segment along y at the origin, 9 points, strength Gamma ds along y.
  std::vector<Vec3> x, a;
  const double gamma = 0.5, ds = 0.1;
  for (int i = -4; i <= 4; ++i) {
    x.emplace_back(0.0, i * ds, 0.0);
    a.emplace_back(0.0, gamma * ds, 0.0);
  }
  s.set_bound_vorticity(x, a, 0.25);
  const std::vector<Vec3> probe{Vec3(0.0, 0.0, 0.5)};
  std::vector<Vec3> u_all, u_wake;
  s.sample_velocity(probe, u_all, Include::All);
  s.sample_velocity(probe, u_wake, Include::WakeOnly);
  EXPECT_EQ(u_wake[0], s.options().u_inf);  // no wake yet: free stream only
  // Biot-Savart of a segment of length L = 0.9 seen from distance d = 0.5 on its bisector:
  // |u| = Gamma/(4 pi d) * 2 sin(theta), tan(theta) = (L/2)/d, along dl x r = y x z = +x.
  // The smoothing (eps = 0.25 < d) and the discrete points change it by < 5%.
  const double th = std::atan(0.45 / 0.5);
  const double expect = gamma / (4 * kPi * 0.5) * 2 * std::sin(th);
  const Vec3 du = u_all[0] - u_wake[0];
  EXPECT_NEAR(du[0], expect, 0.05 * expect);
  EXPECT_NEAR(du[1], 0.0, 1e-3 * expect);
  EXPECT_EQ(s.particles().size(), 0u);  // not advected, not turned into particles
  s.step(0.01);
  EXPECT_EQ(s.particles().size(), 0u);
  s.sample_velocity(probe, u_all, Include::All);  // forgotten after the step
  EXPECT_EQ(u_all[0], s.options().u_inf);
}

TEST(VpmSolver, BoundVorticityActsOnTheWake) {
  // The same ring with and without a bound segment nearby: the wake moves differently.
  VpmSolver s1(small_box()), s2(small_box());
  for (VpmSolver* s : {&s1, &s2}) s->add_vorticity_field(gaussian_ring(s->grid(), ring()));
  s2.set_bound_vorticity({Vec3(0, 0, 0)}, {Vec3(0.0, 0.2, 0.0)}, 0.3);
  s1.step(0.05);
  s2.step(0.05);
  const Vec3 dI = s2.diagnostics().linear_impulse - s1.diagnostics().linear_impulse;
  EXPECT_GT(dI.norm(), 1e-6);
}

TEST(VpmSolver, SampledGradientMatchesFiniteDifferenceOfSampledVelocity) {
  VpmSolver s(small_box(32));
  s.add_vorticity_field(gaussian_ring(s.grid(), ring()));
  const Vec3 x(0.31, -0.22, 0.17);
  std::vector<Mat3> G;
  s.sample_velocity_gradient({x}, G);
  const double d = 1e-4;
  for (int c = 0; c < 3; ++c) {
    std::vector<Vec3> up, um;
    Vec3 e = Vec3::Zero();
    e[c] = d;
    s.sample_velocity({x + e}, up);
    s.sample_velocity({x - e}, um);
    const Vec3 col = (up[0] - um[0]) / (2 * d);
    // Two different discretisations of the same derivative (FD-then-interpolate vs the
    // derivative of the interpolant): they agree to the 4th-order FD error at a/h = 3.2.
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(G[0](r, c), col[r], 0.03 * G[0].norm());
  }
}

TEST(VpmSolver, ReportsLagrangianCflExcessAndContinues) {
  VpmOptions o = small_box();
  o.lcfl_limit = 0.05;
  VpmSolver s(o);
  s.add_vorticity_field(gaussian_ring(o.grid, ring()));
  const Diagnostics& d = s.step(0.05);
  EXPECT_GT(d.lcfl, 0.05);
  EXPECT_EQ(s.cfl_violations(), 1);
  EXPECT_EQ(d.cfl_violations, 1);
}

TEST(VpmSolver, BlowUpThrowsRunErrorNamingTheStep) {
  VpmSolver s(small_box());
  s.add_vorticity_field(gaussian_ring(s.grid(), ring()));
  s.step(0.01);
  try {
    s.step(100.0);  // dt max|grad u| far above lcfl_blowup
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_EQ(e.step(), 2);
    EXPECT_EQ(e.quantity(), "Lagrangian CFL");
  }
}

TEST(VpmSolver, NanThrowsRunError) {
  VpmSolver s(small_box());
  s.add_particles({Vec3(0, 0, 0)}, {Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0)});
  EXPECT_THROW(s.step(0.01), RunError);
}

TEST(VpmSolver, BadOptionsAreInputErrors) {
  VpmOptions o = small_box();
  o.remesh_interval = 0;
  EXPECT_THROW(VpmSolver{o}, InputError);
  o = small_box();
  o.outflow.enabled = true;
  o.outflow.length = 10.0;  // longer than the grid
  EXPECT_THROW(VpmSolver{o}, InputError);
}

TEST(VpmSolver, PointsOutsideTheGridAreRejected) {
  VpmSolver s(small_box());
  std::vector<Vec3> u;
  EXPECT_THROW(s.sample_velocity({Vec3(5, 0, 0)}, u), std::invalid_argument);
  EXPECT_THROW(s.add_particles({Vec3(0, -1.49, 0)}, {Vec3(1, 0, 0)}), std::invalid_argument);
}

TEST(VpmSolver, DeterministicForAThreadCountAndRoundOffAcrossThreadCounts) {
  auto run = [](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    VpmOptions o = small_box();
    o.reproject_interval = 2;
    VpmSolver s(o);
    s.add_vorticity_field(gaussian_ring(o.grid, ring()));
    for (int i = 0; i < 4; ++i) s.step(0.05);
    omp_set_num_threads(saved);
    return s.particles();
  };
  const Particles a = run(2), b = run(2), c = run(1);
  ASSERT_EQ(a.size(), b.size());
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.alpha[k], b.alpha[k]);  // bit-identical
  ASSERT_EQ(a.size(), c.size());
  double amax = 0, dmax = 0;
  for (int k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < a.size(); ++i) {
      amax = std::max(amax, std::fabs(a.alpha[k][i]));
      dmax = std::max(dmax, std::fabs(a.alpha[k][i] - c.alpha[k][i]));
    }
  EXPECT_LT(dmax, 1e-12 * amax);  // round-off (FFTW's threaded plans sum in another order)
}

namespace {

// A straight column omega_z(x, y) (uniform along the periodic z axis, y periodic too) blown by
// the free stream (-1 m/s) towards the unbounded low-X edge for 18 steps of one cell. Its
// stretching omega_z du/dz vanishes and nu = 0, so sum alpha changes only through what leaves
// the grid, what remeshing drops and what the outflow zone removes: the budget must close to
// round-off.
struct ColumnRun {
  Vec3 a0, budget, lost, lost_steps, outflow;
};
ColumnRun blow_column_out(VpmOptions o) {
  o.grid.n = {32, 16, 8};
  o.grid.h = 0.1;
  o.grid.origin = Vec3(-1.6, -0.8, -0.4);
  o.bc = {Boundary::Unbounded, Boundary::Periodic, Boundary::Periodic};
  o.u_inf = Vec3(-1.0, 0.0, 0.0);
  o.reproject = false;
  VpmSolver s(o);
  const double gamma = 0.05, sigma = 0.15;  // m^2/s, m: self-induced speed ~0.05 m/s << 1 m/s
  VectorField w = make_vector_field(o.grid);
  for (int k = 0; k < o.grid.n[2]; ++k)
    for (int j = 0; j < o.grid.n[1]; ++j)
      for (int i = 0; i < o.grid.n[0]; ++i) {
        const Vec3 x = o.grid.node(i, j, k);
        const double r2 = (x[0] + 0.6) * (x[0] + 0.6) + x[1] * x[1];
        w.c[2][o.grid.index(i, j, k)] =
            gamma / (kPi * sigma * sigma) * std::exp(-r2 / sigma / sigma);
      }
  s.add_vorticity_field(w);
  auto sum_alpha = [&] {
    Vec3 a = Vec3::Zero();
    const Particles& p = s.particles();
    for (std::size_t q = 0; q < p.size(); ++q)
      a += Vec3(p.alpha[0][q], p.alpha[1][q], p.alpha[2][q]);
    return a;
  };
  ColumnRun r;
  r.a0 = sum_alpha();
  const Vec3 dropped0 = s.total_dropped();
  r.lost_steps = Vec3::Zero();
  for (int n = 0; n < 18; ++n) r.lost_steps += s.step(0.1).boundary_lost;  // 1.8 m
  r.lost = s.total_boundary_lost();
  r.outflow = s.total_outflow_removed();
  r.budget = sum_alpha() + r.lost + (s.total_dropped() - dropped0) + r.outflow;
  return r;
}

}  // namespace

TEST(VpmSolver, BoundaryLostIsTheVorticityCarriedOutOfAnUnboundedEdge) {
  // Outflow zone off: what leaves is int omega, and it goes into total_boundary_lost().
  const ColumnRun r = blow_column_out(VpmOptions{});
  // int omega_z dV = Gamma L_z = 0.05 * 0.8 m^3/s; the sampled Gaussian sums to it closely.
  ASSERT_NEAR(r.a0[2], 0.04, 1e-3 * 0.04);
  const double scale = r.a0.norm();
  EXPECT_NEAR((r.budget - r.a0).norm(), 0.0, 1e-12 * scale);        // conserved to round-off
  EXPECT_NEAR((r.lost - r.lost_steps).norm(), 0.0, 1e-14 * scale);  // per-step reports add up
  EXPECT_GT(r.lost[2], 0.99 * r.a0[2]);                             // the column has left
  EXPECT_EQ(r.outflow, Vec3::Zero());
}

TEST(VpmSolver, OutflowZoneBudgetClosesWithAndWithoutRemeshing) {
  // The same column through a 1 m outflow zone: strengths damped by f and the closure
  // grad f x u added on the zone's nodes (into the remeshed field, or as particles on the steps
  // without remeshing); both count in total_outflow_removed(), so the budget still closes.
  for (int remesh : {1, 2}) {
    VpmOptions o;
    o.remesh_interval = remesh;
    o.outflow.enabled = true;
    o.outflow.length = 1.0;
    o.outflow.rate = 20.0;
    const ColumnRun r = blow_column_out(o);
    const double scale = r.a0.norm();
    EXPECT_NEAR((r.budget - r.a0).norm(), 0.0, 1e-12 * scale) << "remesh every " << remesh;
    EXPECT_GT(r.outflow[2], 0.5 * r.a0[2]) << "remesh every " << remesh;  // the zone acted
    EXPECT_LT(r.lost[2], 0.5 * r.a0[2]) << "remesh every " << remesh;
  }
}

TEST(VpmSolver, TimesCountTheCallsOfEachPartOfTheStep) {
  VpmOptions o = small_box();
  o.reproject = false;
  VpmSolver s(o);
  s.add_vorticity_field(gaussian_ring(o.grid, ring()));
  s.step(0.05);  // the wake is not yet solved: three stage solves
  s.step(0.05);  // the first stage reuses the end-of-step solve: two
  const VpmTimes& t = s.times();
  EXPECT_EQ(t.step.calls, 2);
  EXPECT_EQ(t.stage_solve.calls, 5);
  EXPECT_EQ(t.m2p.calls, 6);
  EXPECT_EQ(t.stretching.calls, 6);
  EXPECT_EQ(t.rk_update.calls, 6);
  EXPECT_EQ(t.p2m.calls, 3 + 2 + 2);  // stages (3, then 2) and each end of step
  EXPECT_EQ(t.remesh.calls, 2);
  EXPECT_EQ(t.wake_solve.calls, 2);
  EXPECT_EQ(t.diagnostics.calls, 2);
  EXPECT_EQ(t.edges.calls, 2);
  EXPECT_EQ(t.reproject.calls, 0);
  EXPECT_EQ(t.bound_solve.calls, 0);
  EXPECT_EQ(t.sources.calls, 1);
  std::vector<Vec3> u;
  s.sample_velocity({Vec3::Zero()}, u);
  EXPECT_EQ(s.times().sampling.calls, 1);
  t.for_each([](const char* name, const VpmTimes::Part& p) { EXPECT_GE(p.s, 0.0) << name; });
}
