# Coupled bird: one step of the default scenario in a developed wake, its stage split, and the
# period against one 128^3 Poisson velocity solve (docs/PERFORMANCE.md, "Coupling").
if(TARGET flapsim_cases)
  flapsim_bench(coupling_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/coupling_bench.cpp
    LIBS flapsim::app flapsim_cases flapsim::coupling flapsim::scenario)
endif()
