# Each module adds its benchmarks in bench/<module>.cmake with flapsim_bench(...).
file(GLOB bench_cmakes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f IN LISTS bench_cmakes)
  include(${f})
endforeach()
