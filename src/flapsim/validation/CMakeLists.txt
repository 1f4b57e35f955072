# Validation and study code: reference solutions, convergence studies and the drivers of the
# validation cases (the runs whose results are compared with an analytic or published
# reference). The product libraries (vpm, vpm_poisson, multibody, bird, liftingline, ...) hold
# none of it; the scenario kinds in cases/ call these drivers.
file(GLOB validation_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT validation_sources)
  return()
endif()
flapsim_module(validation SOURCES ${validation_sources}
  DEPS flapsim::coupling flapsim::wake flapsim::bird flapsim::liftingline flapsim::vpm
       flapsim::multibody flapsim::control flapsim::polar flapsim::geometry flapsim::io
       flapsim::core Eigen3::Eigen OpenMP::OpenMP_CXX)
