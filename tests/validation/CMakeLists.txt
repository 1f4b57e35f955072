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
