# The flapsim command line. flapsim_app holds the CLI (so tests can drive it in-process);
# the executable adds the registered scenario kinds (src/flapsim/cases, an object library).
find_package(spdlog REQUIRED)
flapsim_module(app SOURCES cli.cpp run.cpp info.cpp result_table.cpp
  DEPS flapsim::scenario flapsim::io CLI11::CLI11 spdlog::spdlog OpenMP::OpenMP_CXX
       PkgConfig::FFTW)
target_compile_definitions(flapsim_app PRIVATE
  FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FLAPSIM_VERSION="${PROJECT_VERSION}"
  FLAPSIM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
if(MPI_CXX_FOUND)
  target_link_libraries(flapsim_app PRIVATE MPI::MPI_CXX)
  target_compile_definitions(flapsim_app PRIVATE FLAPSIM_HAVE_MPI=1)
endif()

add_executable(flapsim main.cpp)
target_link_libraries(flapsim PRIVATE flapsim_app)
if(TARGET flapsim_cases)
  target_link_libraries(flapsim PRIVATE flapsim_cases)
endif()
set_target_properties(flapsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
