flapsim_test(core_tests SOURCES module_graph_test.cpp error_test.cpp LIBS flapsim::core)
