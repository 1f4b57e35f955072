# Validation cases of the immersed lifting line (src/flapsim/validation/wing_*.hpp). The default
# cases use the prescribed wake (fast, in `make test`); the *-vpm cases immerse the line in the
# VPM flow and are long (docs/VALIDATION.md, "Lifting line").
flapsim_validation(elliptic-wing TIMEOUT 600)
flapsim_validation(ll-remap TIMEOUT 300)
flapsim_validation(impulsive-start TIMEOUT 300)
flapsim_validation(elliptic-wing-vpm LONG TIMEOUT 7200)
flapsim_validation(ll-remap-vpm LONG TIMEOUT 3600)
flapsim_validation(impulsive-start-vpm LONG TIMEOUT 3600)

# Their drivers, and the kinds through the command line in-process (bad input, run labels).
# As flapsim_test(), with the test names prefixed "liftingline." (ctest -R liftingline).
add_executable(validation_liftingline_tests liftingline_test.cpp)
target_link_libraries(validation_liftingline_tests PRIVATE flapsim_options flapsim::validation
  flapsim::app flapsim_cases GTest::gtest GTest::gmock GTest::gtest_main)
gtest_discover_tests(validation_liftingline_tests TEST_PREFIX "liftingline."
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS unit TIMEOUT 600 DISCOVERY_TIMEOUT 60)
