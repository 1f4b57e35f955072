# Helpers shared by the module CMakeLists.

# flapsim_module(NAME SOURCES a.cpp ... DEPS flapsim::core Eigen3::Eigen ...)
# Creates the library flapsim_<NAME> with alias flapsim::<NAME>. DEPS are PUBLIC: list only the
# modules this one may use (DESIGN.md); tests/core/module_graph_test checks the #include lines.
function(flapsim_module NAME)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(flapsim_${NAME} ${M_SOURCES})
  add_library(flapsim::${NAME} ALIAS flapsim_${NAME})
  target_link_libraries(flapsim_${NAME} PUBLIC flapsim_options ${M_DEPS})
  set_property(GLOBAL APPEND PROPERTY FLAPSIM_LIBS flapsim::${NAME})
endfunction()

# flapsim_test(NAME SOURCES a_test.cpp ... LIBS flapsim::vpm ... [LABELS unit] [TIMEOUT s])
# One GoogleTest executable; every TEST in it becomes a ctest test with the given labels
# (default "unit"). Tests run from the source dir so they can find data/ and scenarios/.
function(flapsim_test NAME)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${NAME} ${T_SOURCES})
  target_link_libraries(${NAME} PRIVATE flapsim_options ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${NAME} PRIVATE FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} DISCOVERY_TIMEOUT 60)
endfunction()

# flapsim_validation(CASE [LONG] [TIMEOUT s]): a ctest that runs `flapsim validate CASE --json`
# and passes when the case passes. Labelled "validation", plus "long" when LONG (excluded from
# `make test`).
function(flapsim_validation CASE)
  cmake_parse_arguments(V "LONG" "TIMEOUT" "" ${ARGN})
  set(labels validation)
  if(V_LONG)
    list(APPEND labels long)
  endif()
  if(NOT V_TIMEOUT)
    set(V_TIMEOUT 900)
  endif()
  add_test(NAME validate.${CASE} COMMAND flapsim validate ${CASE} --json
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(validate.${CASE} PROPERTIES LABELS "${labels}" TIMEOUT ${V_TIMEOUT})
endfunction()

# flapsim_bench(NAME SOURCES a_bench.cpp ... LIBS flapsim::vpm ...): a Google Benchmark program.
function(flapsim_bench NAME)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${NAME} ${B_SOURCES})
  target_link_libraries(${NAME} PRIVATE flapsim_options ${B_LIBS} benchmark::benchmark)
  target_compile_definitions(${NAME} PRIVATE FLAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_property(GLOBAL APPEND PROPERTY FLAPSIM_BENCHES ${NAME})
endfunction()
