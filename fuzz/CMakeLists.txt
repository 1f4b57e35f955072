# Fuzzing of the readers of user input (fuzz_entries.hpp; fuzz/README.md; `make fuzz`).
#   flapsim_fuzz_entries  the harness bodies, built with every configuration: tests/fuzz runs the
#                         kept regression inputs and the seed corpora through them in make test
#   <reader>_fuzz         libFuzzer programs, only in the fuzz configuration (FLAPSIM_FUZZ=ON,
#                         clang-14: CMakePresets.json "fuzz")
if(NOT TARGET flapsim_cases)
  return()
endif()
find_package(ZLIB REQUIRED)  # the checkpoint harness makes mutated files' checksums right
add_library(flapsim_fuzz_entries OBJECT fuzz_entries.cpp)
target_link_libraries(flapsim_fuzz_entries PUBLIC flapsim_options flapsim_cases ZLIB::ZLIB)
target_include_directories(flapsim_fuzz_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

if(FLAPSIM_FUZZ)
  foreach(h scenario polar checkpoint)
    add_executable(${h}_fuzz ${h}_fuzz.cpp)
    target_link_libraries(${h}_fuzz PRIVATE flapsim_fuzz_entries flapsim_cases)
    target_link_options(${h}_fuzz PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
