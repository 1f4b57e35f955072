// Benchmark of the VPM solver (issue 4): wall time of one full RK3 step (3 stages: P2M, Poisson
// velocity solve, stretching/diffusion, M2P, update; then remeshing and the solve of the new
// wake) and, in the same run as its baseline, of one 3-component unbounded Poisson velocity
// solve, on 64^3 and 128^3 grids holding vorticity everywhere, 1 and 2 threads. Reported: time
// per grid point and the process's peak resident memory (VmHWM). Target: step <= 4x three
// solves; memory < 2 GiB at 128^3.
//
// The step is measured in the steady regime (the previous step's final solve is reused by the
// next first stage, as in a run), after warm-up steps; the small dt keeps the state close to
// the initial one. Reprojection (every 20 steps) is switched off so that every iteration does
// the same work; its cost is one extra solve pair (see docs/performance/vpm.md).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <fstream>
#include <string>

#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/solver.hpp"

using namespace flapsim;
using namespace flapsim::vpm;

namespace {

double peak_rss_mib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB -> MiB
  return 0.0;
}

Grid cube(int n) {
  Grid g;
  g.n = {n, n, n};
  g.h = 1.0 / n;
  g.origin = Vec3::Zero();
  return g;
}

// A smooth solenoidal vorticity field filling the whole box: omega = curl A with
// A = (sin 2pi y sin 2pi z, sin 2pi z sin 2pi x, sin 2pi x sin 2pi y) * (1 + x y z).
VectorField everywhere(const Grid& g) {
  VectorField w = make_vector_field(g);
  const double k = 2 * kPi;
  for (int kk = 0; kk < g.n[2]; ++kk)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Vec3 x = g.node(i, j, kk);
        const std::size_t id = g.index(i, j, kk);
        w.c[0][id] = k * std::cos(k * x[1]) * std::sin(k * x[0]) + 0.3 + 0.1 * x[2];
        w.c[1][id] = k * std::cos(k * x[2]) * std::sin(k * x[1]) - 0.2 + 0.1 * x[0];
        w.c[2][id] = k * std::cos(k * x[0]) * std::sin(k * x[2]) + 0.1 + 0.1 * x[1];
      }
  return w;
}

void set_counters(benchmark::State& state, int n) {
  const double points = double(n) * n * n;
  state.counters["points"] = points;
  state.counters["time_per_point"] = benchmark::Counter(
      points, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["peak_MiB"] = peak_rss_mib();
}

void BM_PoissonVelocity(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const Grid g = cube(n);
  VpmOptions vo;  // the solver's own Poisson settings
  PoissonOptions po;
  po.kernel = vo.green;
  po.eps_over_h = vo.eps_over_h;
  po.planner = vo.planner;
  PoissonSolver ps(g, po);
  const VectorField w = everywhere(g);
  VectorField u = make_vector_field(g);
  ps.velocity(w, u);  // warm-up
  for (auto _ : state) {
    ps.velocity(w, u);
    benchmark::DoNotOptimize(u.c[0].data());
  }
  set_counters(state, n);
}

void BM_Rk3Step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  VpmOptions o;
  o.grid = cube(n);
  o.nu = 1e-3;
  o.reproject = false;
  VpmSolver s(o);
  s.add_vorticity_field(everywhere(o.grid));
  const double dt = 1e-4;
  s.step(dt);  // warm-up: the boundary layer of particles leaves in the first step
  s.step(dt);
  for (auto _ : state) {
    const Diagnostics& d = s.step(dt);
    benchmark::DoNotOptimize(d.enstrophy);
  }
  state.counters["particles"] = double(s.particles().size());
  set_counters(state, n);
}

}  // namespace

BENCHMARK(BM_PoissonVelocity)
    ->Args({64, 1})
    ->Args({64, 2})
    ->Args({128, 1})
    ->Args({128, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Rk3Step)
    ->Args({64, 1})
    ->Args({64, 2})
    ->Args({128, 1})
    ->Args({128, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
