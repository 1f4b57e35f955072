flapsim_test(coupling_tests SOURCES coupling_test.cpp angle_of_attack_test.cpp run_test.cpp follow_test.cpp body_motion_test.cpp checkpoint_test.cpp formation_test.cpp LIBS flapsim::coupling TIMEOUT 300)

# The acceptance of kind formation through the CLI (bit-for-bit with ibis-fixed, the leader
# nearly unaffected, the phase directly behind, bad input): needs the executable.
if(TARGET flapsim)
  add_test(NAME coupling.formation COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/formation_kind_test.sh
    $<TARGET_FILE:flapsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(coupling.formation PROPERTIES LABELS unit TIMEOUT 300)
endif()
