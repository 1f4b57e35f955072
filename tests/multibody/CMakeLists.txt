flapsim_test(multibody_tests
  SOURCES model_test.cpp kinematics_test.cpp dynamics_test.cpp massless_test.cpp
          conservation_test.cpp analytic_test.cpp conditioning_test.cpp
          checks_test.cpp
  LIBS flapsim::multibody
  TIMEOUT 300)
