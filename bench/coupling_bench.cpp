// Benchmark of the coupled bird: wall time of one coupled step (coupling/step.hpp, stages 1-9)
// of the default scenario (scenarios/default.toml: the ibis, body fixed, h = 5 cm), on 2
// threads, in a developed wake: the set-up flies one flapping period first, then each iteration
// is one step. Counters:
//   ms_<part>            the flow solver's split of the step (VpmSolver::times(), vpm/times.hpp)
//                        and the coupling's other stages, ms per step;
//   period_s             steps_per_period x the step's wall time;
//   solve128_ms          one 3-component unbounded Poisson velocity solve on 128^3 nodes (the
//                        baseline of bench/vpm_bench), timed in the same process right after;
//   period_per_solve128  period_s / solve128 (target: <= 20);
//   peak_B_per_node      peak resident memory of the process (getrusage) / flow grid nodes.
//
//   ./coupling_bench                    (docs/PERFORMANCE.md, "Coupling")
#include <benchmark/benchmark.h>
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "flapsim/cases/params.hpp"
#include "flapsim/coupling/resolution.hpp"
#include "flapsim/coupling/step.hpp"
#include "flapsim/scenario/parse.hpp"
#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/solver.hpp"

using namespace flapsim;

namespace {

double peak_rss_bytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return 1024.0 * double(ru.ru_maxrss);  // KiB on Linux
}

// The coupled model of scenarios/default.toml, as `flapsim run` builds it (run_coupled).
coupling::CouplingOptions default_model() {
  const scenario::Scenario sc =
      scenario::load_scenario(std::string(FLAPSIM_SOURCE_DIR) + "/scenarios/default.toml");
  return coupling::apply(cases::coupling_from(sc.params), cases::resolution_from(sc.params),
                         cases::domain_from(sc.params));
}

// Wall time (s) of one warm 3-component velocity solve of a smooth field on 128^3 nodes, fully
// unbounded, with the flow solver's default options (bench/vpm_bench's BM_PoissonVelocity).
double solve128_s() {
  vpm::Grid g;
  g.n = {128, 128, 128};
  g.h = 1.0 / 128;
  const vpm::VpmOptions vo;
  vpm::PoissonOptions po;
  po.bc = vo.bc;
  po.kernel = vo.green;
  po.eps_over_h = vo.eps_over_h;
  po.planner = vo.planner;
  vpm::PoissonSolver ps(g, po);
  vpm::VectorField w = vpm::make_vector_field(g), u = vpm::make_vector_field(g);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Vec3 x = g.node(i, j, k) - Vec3::Constant(0.5);
        const double b = std::exp(-x.squaredNorm() / 0.02);
        const std::size_t id = g.index(i, j, k);
        w.c[0][id] = b * x[1], w.c[1][id] = -b * x[0], w.c[2][id] = 0.3 * b;
      }
  ps.velocity(w, u);  // warm-up
  constexpr int kSolves = 4;
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < kSolves; ++r) ps.velocity(w, u);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kSolves;
}

void BM_CoupledStep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const coupling::CouplingOptions o = default_model();
  coupling::CoupledBird bird(o);
  const long spp = std::lround(1.0 / (o.gait.f * o.dt));
  for (long i = 0; i < spp; ++i) bird.step();  // one period of wake
  const coupling::StageTimes before = bird.times();
  double step_s = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const coupling::StepReport& r = bird.step();
    benchmark::DoNotOptimize(r.force_line);
    step_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double n = double(state.iterations());
  const coupling::StageTimes& after = bird.times();
  auto ms = [&](double a, double b) { return 1e3 * (a - b) / n; };
  state.counters["ms_vpm_step"] = ms(after.vpm_step, before.vpm_step);
  state.counters["ms_flow_sample"] = ms(after.flow_sample, before.flow_sample);
  state.counters["ms_lines"] = ms(after.lines + after.geometry, before.lines + before.geometry);
  state.counters["ms_circulation"] = ms(after.circulation, before.circulation);
  std::vector<double> b;
  before.vpm.for_each([&](const char*, const vpm::VpmTimes::Part& p) { b.push_back(p.s); });
  std::size_t i = 0;
  after.vpm.for_each([&](const char* name, const vpm::VpmTimes::Part& p) {
    const double v = ms(p.s, b[i++]);
    if (v > 0 && std::string(name) != "step") state.counters[std::string("ms_vpm_") + name] = v;
  });
  const std::size_t nodes = bird.flow().grid().size();
  state.counters["grid_nodes"] = double(nodes);
  state.counters["particles"] = double(bird.flow().particles().size());
  state.counters["steps_per_period"] = double(spp);
  const double period_s = double(spp) * step_s / n;
  state.counters["period_s"] = period_s;
  state.counters["peak_B_per_node"] = peak_rss_bytes() / double(nodes);
  const double solve = solve128_s();
  state.counters["solve128_ms"] = 1e3 * solve;
  state.counters["period_per_solve128"] = period_s / solve;
}

}  // namespace

BENCHMARK(BM_CoupledStep)->Arg(2)->Iterations(15)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
