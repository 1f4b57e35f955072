# Vortex particle-mesh solver: one full RK3 step against three Poisson solves.
flapsim_bench(vpm_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/vpm_bench.cpp LIBS flapsim::vpm)
