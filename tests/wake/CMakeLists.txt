flapsim_test(wake_tests SOURCES control_volume_test.cpp frozen_wake_test.cpp
  LIBS flapsim::wake flapsim::vpm flapsim::validation)
