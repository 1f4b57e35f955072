# Benchmark of the FFT Poisson solver (src/flapsim/vpm/poisson.hpp); results in
# docs/PERFORMANCE.md, "VPM".
flapsim_bench(vpm_poisson_bench SOURCES vpm_poisson_bench.cpp
  LIBS flapsim::vpm_poisson flapsim::validation)
