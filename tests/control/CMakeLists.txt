flapsim_test(control_tests
  SOURCES period_average_test.cpp sensitivity_test.cpp allocation_test.cpp pid_test.cpp
          longitudinal_test.cpp equilibrium_test.cpp trim_controller_test.cpp
  LIBS flapsim::control)
flapsim_test(control_pitch_loop_tests
  SOURCES pitch_loop_test.cpp
  LIBS flapsim::control flapsim::bird)
