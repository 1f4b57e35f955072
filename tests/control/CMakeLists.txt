flapsim_test(control_tests
  SOURCES period_average_test.cpp sensitivity_test.cpp allocation_test.cpp pid_test.cpp
          longitudinal_test.cpp equilibrium_test.cpp trim_controller_test.cpp
  LIBS flapsim::control)
