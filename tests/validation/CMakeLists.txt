# Validation cases run through the CLI (`flapsim validate CASE --json`), one ctest each.
# Each module lists its cases in tests/validation/<module>.cmake with flapsim_validation(...).
file(GLOB validation_cmakes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f IN LISTS validation_cmakes)
  include(${f})
endforeach()

# Every scenario file shipped in scenarios/ parses against its kind's schema.
file(GLOB_RECURSE shipped_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.toml)
if(shipped_scenarios)
  add_test(NAME scenarios.parse COMMAND flapsim check ${shipped_scenarios}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenarios.parse PROPERTIES LABELS "unit")
endif()

# The parameter groups of the scenario kinds (cases/params.hpp), against the built-in models.
add_executable(validation_params_tests params_test.cpp)
target_link_libraries(validation_params_tests PRIVATE flapsim_options flapsim::app flapsim_cases
  GTest::gtest GTest::gtest_main)
gtest_discover_tests(validation_params_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  PROPERTIES LABELS unit TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# `flapsim check` prints the size of a coupled run and refuses one that cannot fit in memory.
add_test(NAME check.memory_estimate COMMAND flapsim check scenarios/default.toml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(check.memory_estimate PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "flow grid  98 x 37 x 31 = 112406 nodes.*memory     about [0-9.]+ GiB")
add_test(NAME check.memory_refused COMMAND flapsim check scenarios/default.toml
  --set resolution.h=0.002 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(check.memory_refused PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "resolution.h: the flow grid of .* needs about .* GiB of memory, and .* available: raise resolution.h")
