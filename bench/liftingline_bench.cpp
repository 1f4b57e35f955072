// Lifting-line work per step on the elliptic-wing configuration (AR 8, h = b/n, n/2 cosine
// intervals, U dt = 2h, core 2h), against one VpmSolver::step with that wing's wake on the
// grid of the elliptic-wing-vpm case (3.5 b x 1.5 b x b at the same h). The line's work is
//   BM_LiftingLineStep: solve_step (sheet, self-induction, Newton circulation, forces) + shed
//                       and bound particles + end_step, from a started state restored each time;
//   BM_LineSampling:    the wake-only velocity at the points (the solver's M2P gather);
//   BM_LineFeed:        add_particles (shed) + set_bound_vorticity (bound, spread on the grid).
// Their sum over BM_VpmStepWithWing is the line's share of a step (target < 5 %,
// docs/PERFORMANCE.md, "Lifting line").
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "flapsim/liftingline/planform.hpp"
#include "flapsim/liftingline/solve.hpp"
#include "flapsim/polar/thin_airfoil.hpp"
#include "flapsim/vpm/solver.hpp"

namespace ll = flapsim::liftingline;
using flapsim::Vec3;

namespace {

struct Setup {
  double b = 1, U = 10, h, dt;
  ll::LineParams p;
  std::vector<ll::Line> lines;
  ll::LineGeometry geometry;
  explicit Setup(int n) : h(b / n), dt(2 * h / U), lines(1) {
    p.spacing = h;
    p.delta = 2 * h;
    p.particle_volume = h * h * h;
    lines[0].polar = std::make_shared<flapsim::polar::ThinAirfoilPolar>();
    const double c0 = 4 * b / (flapsim::kPi * 8);
    geometry = ll::straight_wing(
        ll::cosine_stations(b, n / 2), [&](double y) { return ll::elliptic_chord(y, b, c0); },
        5 * flapsim::kDegToRad, Vec3::Zero(), Vec3::Zero());
    lines[0].geometry = geometry;
  }
  std::vector<std::vector<Vec3>> uniform() const {
    return {std::vector<Vec3>(geometry.size(), Vec3(-U, 0, 0.3))};
  }
};

void BM_LiftingLineStep(benchmark::State& st) {
  Setup s(static_cast<int>(st.range(0)));
  const auto u = s.uniform();
  ll::solve_step(s.lines, u, s.p, s.dt);  // warm-up: a started line
  ll::end_step(s.lines);
  const std::vector<ll::Line> saved = s.lines;
  std::vector<ll::VortexParticle> shed, bound;
  for (auto _ : st) {
    st.PauseTiming();
    s.lines = saved;
    shed.clear();
    bound.clear();
    st.ResumeTiming();
    s.lines[0].geometry = s.geometry;
    ll::solve_step(s.lines, u, s.p, s.dt);
    ll::shed_particles(s.lines, s.p, shed);
    ll::bound_particles(s.lines, s.p, bound);
    ll::end_step(s.lines);
    benchmark::DoNotOptimize(shed.data());
  }
  st.counters["points"] = static_cast<double>(s.geometry.size());
  st.counters["particles_shed"] = static_cast<double>(shed.size());
}
BENCHMARK(BM_LiftingLineStep)->Arg(32)->Arg(48)->Arg(64)->Arg(96)->Unit(benchmark::kMillisecond);

/// A VPM solver on the elliptic-wing-vpm grid after 20 coupled steps of the wing.
struct Coupled {
  Setup s;
  flapsim::vpm::VpmOptions o;
  std::unique_ptr<flapsim::vpm::VpmSolver> vpm;
  std::vector<ll::VortexParticle> shed, bound;
  explicit Coupled(int n) : s(n) {
    o.grid.h = s.h;
    o.grid.origin = Vec3(-3 * s.b, -0.75 * s.b, -0.5 * s.b);
    o.grid.n = {static_cast<int>(3.5 * n), static_cast<int>(1.5 * n) + 1, n + 1};
    o.u_inf = Vec3(-s.U, 0, 0);
    o.outflow.enabled = true;
    o.outflow.length = 0.5 * s.b;
    o.outflow.rate = 4 * s.U / s.b;
    o.reproject = false;  // the cases reproject wake + bound themselves (every 20 steps)
    vpm = std::make_unique<flapsim::vpm::VpmSolver>(o);
    for (int i = 0; i < 20; ++i) {
      std::vector<Vec3> u;
      vpm->sample_velocity(points(), u, flapsim::vpm::Include::WakeOnly);
      s.lines[0].geometry = s.geometry;
      ll::solve_step(s.lines, {u}, s.p, s.dt);
      shed.clear();
      bound.clear();
      ll::shed_particles(s.lines, s.p, shed);
      ll::bound_particles(s.lines, s.p, bound);
      feed();
      ll::end_step(s.lines);
      vpm->step(s.dt);
    }
  }
  std::vector<Vec3> points() const {
    std::vector<Vec3> x;
    for (const auto& q : s.geometry) x.push_back(q.x);
    return x;
  }
  void feed() {
    std::vector<Vec3> x, a;
    for (const auto& q : shed) x.push_back(q.x), a.push_back(q.alpha);
    vpm->add_particles(x, a);
    x.clear();
    a.clear();
    for (const auto& q : bound) x.push_back(q.x), a.push_back(q.alpha);
    vpm->set_bound_vorticity(x, a);
  }
};

void BM_LineSampling(benchmark::State& st) {
  Coupled c(static_cast<int>(st.range(0)));
  const std::vector<Vec3> x = c.points();
  std::vector<Vec3> u;
  c.vpm->sample_velocity(x, u, flapsim::vpm::Include::WakeOnly);  // wake velocity is current
  for (auto _ : st) {
    c.vpm->sample_velocity(x, u, flapsim::vpm::Include::WakeOnly);
    benchmark::DoNotOptimize(u.data());
  }
}
BENCHMARK(BM_LineSampling)->Arg(48)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_LineFeed(benchmark::State& st) {
  Coupled c(static_cast<int>(st.range(0)));
  const flapsim::vpm::Particles saved = c.vpm->particles();
  for (auto _ : st) {
    st.PauseTiming();
    c.vpm->set_particles(saved);
    st.ResumeTiming();
    c.feed();
  }
}
BENCHMARK(BM_LineFeed)->Arg(48)->Arg(64)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_VpmStepWithWing(benchmark::State& st) {
  Coupled c(static_cast<int>(st.range(0)));
  flapsim::vpm::VpmSolver& vpm = *c.vpm;
  const flapsim::vpm::Particles saved = vpm.particles();
  for (auto _ : st) {
    st.PauseTiming();
    vpm.set_particles(saved);
    c.feed();
    st.ResumeTiming();
    vpm.step(c.s.dt);
  }
  st.counters["nodes"] = static_cast<double>(c.o.grid.size());
  st.counters["particles"] = static_cast<double>(saved.size());
}
BENCHMARK(BM_VpmStepWithWing)->Arg(48)->Arg(64)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
BENCHMARK_MAIN();
