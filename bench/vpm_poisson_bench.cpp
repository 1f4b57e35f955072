// Wall time of one Poisson solve (src/flapsim/vpm/poisson.hpp) on n^3 nodes, fully unbounded
// (the domain is doubled to (2n)^3), on 1 and 2 threads: the 3-component velocity (the solve
// the VPM step uses), the 3-component stream function and the scalar solve. Counters: ns per
// grid point, process CPU time per solve (all threads), peak resident memory of the process
// (getrusage), the bytes the solver holds per grid node (PoissonSolver::bytes), and the relative
// L2/max velocity errors on the compact C-infinity bump of validation/poisson_fields.hpp (the
// accuracy of that run).
//
// BM_BirdGrid_Velocity: the velocity solve on the default coupled run's flow grid (98 x 37 x 31
// nodes, h = 5 cm, unbounded, Estimate plans as the run), with the FFT-friendly padding
// (arg 1: 196 x 80 x 64) and with the exact doubling (arg 0: 196 x 74 x 62) as its baseline.
//
//   ./vpm_poisson_bench --benchmark_filter=Velocity   (docs/PERFORMANCE.md, "VPM")
//   ./vpm_poisson_bench --benchmark_filter=BirdGrid   (docs/PERFORMANCE.md, "Poisson solver")
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>

#include "flapsim/validation/poisson_fields.hpp"
#include "flapsim/vpm/poisson.hpp"

namespace {

using namespace flapsim;
using namespace flapsim::vpm;
using namespace flapsim::validation;

double process_cpu_s() {  // user + system time of all threads of the process
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

double peak_rss_mib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

Grid blob_grid(int n) {
  Grid g;
  g.n = {n, n, n};
  g.h = 2.0 / n;
  g.origin = Vec3::Constant(-1.0 + 0.5 * g.h);
  return g;
}

enum class What { Velocity, Streamfunction, Scalar };

void run(benchmark::State& state, What what, GreenKernel kernel, CurlMethod curl) {
  const int n = int(state.range(0));
  const Grid g = blob_grid(n);
  PoissonOptions o;
  o.kernel = kernel;
  o.curl = curl;
  o.threads = int(state.range(1));
  o.planner = FftPlanner::Measure;
  PoissonSolver solver(g, o);
  BumpBlob blob;
  VectorField w, uref, u = make_vector_field(g);
  sample(
      g, [&](const Vec3& x) { return blob.omega(x); }, w);
  ScalarField f{w.c[0]}, phi = make_scalar_field(g);
  // One untimed solve: the benchmark measures the solve as the VPM step repeats it.
  if (what == What::Scalar)
    solver.scalar(f, phi);
  else
    solver.velocity(w, u);
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    switch (what) {
      case What::Velocity:
        solver.velocity(w, u);
        break;
      case What::Streamfunction:
        solver.streamfunction(w, u);
        break;
      case What::Scalar:
        solver.scalar(f, phi);
        break;
    }
    benchmark::ClobberMemory();
  }
  state.counters["process_cpu_ms"] =
      1e3 * (process_cpu_s() - cpu0) /
      double(std::max<benchmark::IterationCount>(1, state.iterations()));
  const double points = double(g.size());
  state.counters["ns_per_point"] = benchmark::Counter(
      points * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
  state.counters["solver_B_per_node"] = double(solver.bytes()) / double(g.size());
  if (what == What::Velocity) {
    sample(
        g, [&](const Vec3& x) { return blob.velocity(x); }, uref);
    const FieldError e = field_error(u, uref);
    state.counters["err_l2"] = e.l2_rel;
    state.counters["err_max"] = e.max_rel;
  }
}

void BM_Velocity_Hej6(benchmark::State& s) {
  run(s, What::Velocity, GreenKernel::Hej6, CurlMethod::GreenGradient);
}
void BM_Velocity_Hej2(benchmark::State& s) {
  run(s, What::Velocity, GreenKernel::Hej2, CurlMethod::GreenGradient);
}
void BM_VelocitySpectralCurl_Hej6(benchmark::State& s) {
  run(s, What::Velocity, GreenKernel::Hej6, CurlMethod::Spectral);
}
void BM_Streamfunction_Hej6(benchmark::State& s) {
  run(s, What::Streamfunction, GreenKernel::Hej6, CurlMethod::GreenGradient);
}
void BM_Scalar_Hej6(benchmark::State& s) {
  run(s, What::Scalar, GreenKernel::Hej6, CurlMethod::GreenGradient);
}

// Default coupled run's grid: the velocity of a smooth random-phase field (the timing does not
// depend on the values).
void BM_BirdGrid_Velocity(benchmark::State& state) {
  Grid g;
  g.n = {98, 37, 31};
  g.h = 0.05;
  PoissonOptions o;
  o.fft_friendly = state.range(0) != 0;
  o.threads = int(state.range(1));
  PoissonSolver solver(g, o);
  VectorField w = make_vector_field(g), u = make_vector_field(g);
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < g.size(); ++i) w.c[c][i] = std::sin(0.37 * double(i) + c);
  solver.velocity(w, u);  // warm-up
  for (auto _ : state) {
    solver.velocity(w, u);
    benchmark::ClobberMemory();
  }
  const auto M = solver.transform_lengths();
  state.counters["M_points"] = double(M[0]) * M[1] * M[2];
  state.counters["solver_B_per_node"] = double(solver.bytes()) / double(g.size());
  state.counters["ns_per_point"] =
      benchmark::Counter(double(g.size()) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}
BENCHMARK(BM_BirdGrid_Velocity)
    ->ArgNames({"fft_friendly", "threads"})
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

#define FLAPSIM_POISSON_ARGS \
  ArgsProduct({{64, 128}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0)
BENCHMARK(BM_Velocity_Hej6)->FLAPSIM_POISSON_ARGS;
BENCHMARK(BM_Velocity_Hej2)->FLAPSIM_POISSON_ARGS;
BENCHMARK(BM_VelocitySpectralCurl_Hej6)->FLAPSIM_POISSON_ARGS;
BENCHMARK(BM_Streamfunction_Hej6)->FLAPSIM_POISSON_ARGS;
BENCHMARK(BM_Scalar_Hej6)->FLAPSIM_POISSON_ARGS;

}  // namespace

BENCHMARK_MAIN();
