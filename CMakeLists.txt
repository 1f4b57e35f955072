cmake_minimum_required(VERSION 3.25)
project(flapsim VERSION 0.1.0 LANGUAGES CXX)

# flapsim: controlled flapping flight (multibody bird + vortex particle-mesh flow).
# Modules live in src/flapsim/<module>/ and are added in dependency order (DESIGN.md):
# a module's CMakeLists may link only the modules DESIGN allows it to use.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FLAPSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLAPSIM_WERROR "Treat warnings as errors" OFF)
option(FLAPSIM_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(FLAPSIM_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; the \"fuzz\" preset)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
find_library(FFTW_OMP_LIB fftw3_omp REQUIRED)
find_package(MPI COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GTest REQUIRED)
if(FLAPSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Common compile options for every flapsim target.
add_library(flapsim_options INTERFACE)
target_compile_options(flapsim_options INTERFACE -Wall -Wextra)
if(FLAPSIM_WERROR)
  target_compile_options(flapsim_options INTERFACE -Werror)
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  # -march is left at the default so that a binary runs on every machine of this class.
  target_compile_options(flapsim_options INTERFACE -O3)
endif()
if(FLAPSIM_SANITIZE)
  target_compile_options(flapsim_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(flapsim_options INTERFACE -fsanitize=address,undefined)
endif()
if(FLAPSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLAPSIM_FUZZ needs clang (libFuzzer): use the \"fuzz\" preset")
  endif()
  target_compile_options(flapsim_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(flapsim_options INTERFACE -fsanitize=address,undefined)
endif()
target_include_directories(flapsim_options INTERFACE ${PROJECT_SOURCE_DIR}/src)

include(cmake/flapsim.cmake)

enable_testing()
include(GoogleTest)

# Modules in dependency order; a module is built when its folder has a CMakeLists.txt.
set(FLAPSIM_MODULES core io scenario multibody vpm polar geometry liftingline bird control wake coupling validation cases app)
# While several modules are being written at once, a developer can configure only some of them:
#   cmake -B build/x -DFLAPSIM_ONLY="core;io;scenario;vpm"   (tests and benches follow)
set(FLAPSIM_ONLY "" CACHE STRING "if not empty: build only these modules (semicolon list)")
if(FLAPSIM_ONLY)
  set(FLAPSIM_MODULES_ALL ${FLAPSIM_MODULES})
  set(FLAPSIM_MODULES "")
  foreach(m IN LISTS FLAPSIM_MODULES_ALL)
    if(m IN_LIST FLAPSIM_ONLY)
      list(APPEND FLAPSIM_MODULES ${m})
    endif()
  endforeach()
endif()
foreach(m IN LISTS FLAPSIM_MODULES)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/flapsim/${m}/CMakeLists.txt)
    add_subdirectory(src/flapsim/${m})
  endif()
endforeach()

# The fuzzing harnesses' bodies (always) and libFuzzer programs (FLAPSIM_FUZZ only).
add_subdirectory(fuzz)

# Tests mirror the modules: tests/<module>/CMakeLists.txt.
# tests/validation holds the validation cases run through the CLI (and the tests of the
# validation library): it needs the executable.
set(test_dirs ${FLAPSIM_MODULES})
list(REMOVE_ITEM test_dirs validation)
if(TARGET flapsim)
  list(APPEND test_dirs validation)
endif()
list(APPEND test_dirs fuzz)
foreach(m IN LISTS test_dirs)
  if(EXISTS ${PROJECT_SOURCE_DIR}/tests/${m}/CMakeLists.txt)
    add_subdirectory(tests/${m})
  endif()
endforeach()

# Studies: programs behind numbers and figures of the docs, built but not run by ctest.
add_subdirectory(studies)

if(FLAPSIM_BUILD_BENCH AND NOT FLAPSIM_ONLY)
  add_subdirectory(bench)
endif()
