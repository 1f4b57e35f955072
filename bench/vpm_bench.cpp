// Benchmark of the VPM solver: wall time of one full RK3 step (3 stages: P2M, Poisson
// velocity solve, stretching/diffusion, M2P, update; then remeshing and the solve of the new
// wake) against its baseline, one 3-component unbounded Poisson velocity solve, on 64^3 and
// 128^3 grids holding vorticity everywhere, 1 and 2 threads. Reported: time per grid point and
// the process's peak resident memory (VmHWM, reset at the start of each benchmark; also per grid
// point, peak_B_per_point). Target: step <= 4x three solves; memory < 2 GiB at 128^3.
//
// The baseline is exactly the solve a step performs: the VpmSolver's own PoissonSolver object
// (VpmSolver::poisson_solver(): same plans, Green's spectra, threads and grid) applied to the
// solver's current nodal vorticity, warm (after warm-up steps), over several iterations.
// BM_Rk3Step also times three such solves after every step (outside the step's timing) and
// reports the ratio step / (3 solves) of the same iterations (counter step_per_3solves), so the
// ratio is measured under the same load as the step. Its counters ms_<part> are the step's own
// split (VpmSolver::times(), vpm/times.hpp), ms per step over the timed steps.
//
// The step is measured in the steady regime (the previous step's final solve is reused by the
// next first stage, as in a run), after warm-up steps; the small dt keeps the state close to
// the initial one. Reprojection (every 20 steps) is switched off so that every iteration does
// the same work; its cost is three extra solves every 20 steps (docs/PERFORMANCE.md, "VPM").
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "flapsim/vpm/interp.hpp"
#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/solver.hpp"
#include "flapsim/vpm/stencil.hpp"

using namespace flapsim;
using namespace flapsim::vpm;

namespace {

// Resets the process's peak resident set (VmHWM) to the current one (Linux clear_refs "5"), so
// that each benchmark reports its own peak rather than the largest one run before it.
void reset_peak_rss() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
}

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

// A smooth vorticity field filling the whole box (every node carries a particle).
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

constexpr double kDt = 1e-4;  // s; dt max|grad u| ~ 3e-3: the state hardly changes

// A VpmSolver in the steady regime: vorticity everywhere, two warm-up steps (the boundary
// layer of particles whose support leaves the grid goes in the first one).
std::unique_ptr<VpmSolver> warm_solver(int n, int threads) {
  reset_peak_rss();
  omp_set_num_threads(threads);
  VpmOptions o;
  o.grid = cube(n);
  o.nu = 1e-3;
  o.reproject = false;
  auto s = std::make_unique<VpmSolver>(o);
  s->add_vorticity_field(everywhere(o.grid));
  s->step(kDt);
  s->step(kDt);
  return s;
}

void set_counters(benchmark::State& state, int n) {
  const double points = double(n) * n * n;
  state.counters["points"] = points;
  state.counters["time_per_point"] = benchmark::Counter(
      points, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["peak_MiB"] = peak_rss_mib();
  state.counters["peak_B_per_point"] = peak_rss_mib() * 1024.0 * 1024.0 / points;
}

// The step's split (VpmSolver::times()) over the timed steps: ms per step of each part.
void set_part_counters(benchmark::State& state, const VpmTimes& before, const VpmTimes& after) {
  const double steps = double(state.iterations());
  std::vector<std::pair<const char*, double>> b;
  before.for_each([&](const char* name, const VpmTimes::Part& p) { b.emplace_back(name, p.s); });
  std::size_t i = 0;
  after.for_each([&](const char* name, const VpmTimes::Part& p) {
    const double ms = 1e3 * (p.s - b[i++].second) / steps;
    if (ms > 0) state.counters[std::string("ms_") + name] = ms;
  });
}

void BM_PoissonVelocity(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto s = warm_solver(n, static_cast<int>(state.range(1)));
  PoissonSolver& ps = s->poisson_solver();
  const VectorField& w = s->vorticity();
  VectorField u = make_vector_field(s->grid());
  ps.velocity(w, u);  // warm-up
  for (auto _ : state) {
    ps.velocity(w, u);
    benchmark::DoNotOptimize(u.c[0].data());
  }
  set_counters(state, n);
}

void BM_Rk3Step(benchmark::State& state) {
  using clock = std::chrono::steady_clock;
  const int n = static_cast<int>(state.range(0));
  auto s = warm_solver(n, static_cast<int>(state.range(1)));
  VectorField u = make_vector_field(s->grid());
  double step_s = 0.0, solves_s = 0.0;
  const VpmTimes before = s->times();
  VpmTimes after;
  for (auto _ : state) {
    const auto t0 = clock::now();
    const Diagnostics& d = s->step(kDt);
    benchmark::DoNotOptimize(d.enstrophy);
    const auto t1 = clock::now();
    state.PauseTiming();
    after = s->times();  // (the baseline solves below are outside the solver's timers)
    const VectorField& w = s->vorticity();
    const auto t2 = clock::now();
    for (int r = 0; r < 3; ++r) s->poisson_solver().velocity(w, u);
    const auto t3 = clock::now();
    benchmark::DoNotOptimize(u.c[0].data());
    step_s += std::chrono::duration<double>(t1 - t0).count();
    solves_s += std::chrono::duration<double>(t3 - t2).count();
    state.ResumeTiming();
  }
  state.counters["particles"] = double(s->particles().size());
  state.counters["solve_ms"] = 1e3 * solves_s / (3.0 * double(state.iterations()));
  state.counters["step_per_3solves"] = step_s / solves_s;
  set_counters(state, n);
  set_part_counters(state, before, after);
}

// The parts of a step, each on its own (for the breakdown in docs/PERFORMANCE.md, "VPM"): the
// particles of a warm solver displaced by a fraction of a cell, as at an RK stage.
enum class Part { P2M, M2P6, Stretching };

void BM_StepPart(benchmark::State& state, Part part) {
  const int n = static_cast<int>(state.range(0));
  auto s = warm_solver(n, static_cast<int>(state.range(1)));
  const Grid& g = s->grid();
  Particles p = s->particles();
  for (std::size_t q = 0; q < p.size(); ++q)
    for (int a = 0; a < 3; ++a) p.x[a][q] += 0.01 * g.h * std::sin(double(q % 97) + a);
  Interpolator ip(g, {false, false, false}, Kernel::M4p);
  Stencils st(g, {false, false, false});
  VectorField w = make_vector_field(g), u = make_vector_field(g), rhs = make_vector_field(g);
  ip.p2m(p, w);
  s->poisson_solver().velocity(w, u);
  std::vector<double> f6;
  st.stretching_diffusion_interleaved(u, w, 1e-3, f6);
  std::array<std::vector<double>, 6> out;
  for (auto& o : out) o.resize(p.size());
  for (auto _ : state) {
    switch (part) {
      case Part::P2M:
        ip.p2m(p, w);
        break;
      case Part::M2P6:  // velocity and rhs, interleaved (as in a stage)
        ip.m2p_interleaved(f6.data(), 6, {p.x[0].data(), p.x[1].data(), p.x[2].data()}, p.size(),
                           {out[0].data(), out[1].data(), out[2].data(), out[3].data(),
                            out[4].data(), out[5].data()});
        break;
      case Part::Stretching:
        benchmark::DoNotOptimize(st.stretching_diffusion_interleaved(u, w, 1e-3, f6));
        break;
    }
    benchmark::ClobberMemory();
  }
  set_counters(state, n);
}
void BM_P2M(benchmark::State& s) { BM_StepPart(s, Part::P2M); }
void BM_M2P6(benchmark::State& s) { BM_StepPart(s, Part::M2P6); }
void BM_Stretching(benchmark::State& s) { BM_StepPart(s, Part::Stretching); }

}  // namespace

BENCHMARK(BM_P2M)->ArgsProduct({{64, 128}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_M2P6)->ArgsProduct({{64, 128}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Stretching)
    ->ArgsProduct({{64, 128}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Several warm iterations each (a 128^3 step takes seconds).
BENCHMARK(BM_PoissonVelocity)
    ->Args({64, 1})
    ->Args({64, 2})
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PoissonVelocity)
    ->Args({128, 1})
    ->Args({128, 2})
    ->Iterations(6)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Rk3Step)
    ->Args({64, 1})
    ->Args({64, 2})
    ->Iterations(8)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Rk3Step)
    ->Args({128, 1})
    ->Args({128, 2})
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
