flapsim_test(app_tests SOURCES cli_test.cpp result_table_test.cpp LIBS flapsim::app)

# Interrupting a running process (SIGTERM, SIGINT, twice): needs the executable.
if(TARGET flapsim)
  add_test(NAME app.interrupt COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh
    $<TARGET_FILE:flapsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(app.interrupt PROPERTIES LABELS unit TIMEOUT 300)
  # A NaN written into each solver's state stops every kind family with step and quantity.
  add_test(NAME app.nan COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nan_test.sh
    $<TARGET_FILE:flapsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(app.nan PROPERTIES LABELS unit TIMEOUT 300)
endif()

# Checkpoint and resume after kill -9 and SIGTERM, bit-identical; refused checkpoints (exit 2).
if(TARGET flapsim)
  add_test(NAME app.resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.sh
    $<TARGET_FILE:flapsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(app.resume PROPERTIES LABELS unit TIMEOUT 300)
  # The same for the free-flight kinds: ibis-trim and a two-flight power-table.
  add_test(NAME app.resume.flight COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume_flight_test.sh
    $<TARGET_FILE:flapsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(app.resume.flight PROPERTIES LABELS unit TIMEOUT 300)
endif()
