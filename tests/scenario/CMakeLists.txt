flapsim_test(scenario_tests SOURCES scenario_test.cpp LIBS flapsim::scenario)
