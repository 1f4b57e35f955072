# Two libraries, so that the Poisson solver builds and tests on its own:
#   flapsim::vpm_poisson  grid, fields, Green's functions, unbounded/periodic FFT Poisson solver
#                         (files grid*.cpp field*.cpp green*.cpp poisson*.cpp)
#   flapsim::vpm          everything else: particles, kernels, RK3, remesh, reprojection, ...
file(GLOB vpm_all CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB vpm_poisson_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/grid*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/field*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/green*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/poisson*.cpp)
set(vpm_sources ${vpm_all})
if(vpm_poisson_sources)
  list(REMOVE_ITEM vpm_sources ${vpm_poisson_sources})
endif()
if(vpm_poisson_sources)
  flapsim_module(vpm_poisson SOURCES ${vpm_poisson_sources}
    DEPS flapsim::core Eigen3::Eigen PkgConfig::FFTW ${FFTW_OMP_LIB} OpenMP::OpenMP_CXX)
endif()
if(vpm_sources)
  flapsim_module(vpm SOURCES ${vpm_sources} DEPS flapsim::vpm_poisson OpenMP::OpenMP_CXX)
endif()
