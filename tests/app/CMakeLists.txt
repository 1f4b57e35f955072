flapsim_test(app_tests SOURCES cli_test.cpp result_table_test.cpp LIBS flapsim::app)
