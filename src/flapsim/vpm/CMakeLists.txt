# Two libraries, so that the Poisson solver builds and tests on its own:
#   flapsim::vpm_poisson  grid, fields, Green's functions, unbounded/periodic FFT Poisson solver
#                         (green.cpp, poisson.cpp, poisson_green.cpp; grid.hpp holds the grid
#                         and fields)
#   flapsim::vpm          everything else: particles, kernels, RK3, remesh, reprojection, ...
# Reference fields, convergence studies and validation runs live in src/flapsim/validation/.
set(vpm_poisson_sources ${CMAKE_CURRENT_SOURCE_DIR}/green.cpp ${CMAKE_CURRENT_SOURCE_DIR}/poisson.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/poisson_green.cpp)
file(GLOB vpm_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM vpm_sources ${vpm_poisson_sources})
flapsim_module(vpm_poisson SOURCES ${vpm_poisson_sources}
  DEPS flapsim::core Eigen3::Eigen PkgConfig::FFTW ${FFTW_OMP_LIB} OpenMP::OpenMP_CXX)
flapsim_module(vpm SOURCES ${vpm_sources} DEPS flapsim::vpm_poisson OpenMP::OpenMP_CXX)
