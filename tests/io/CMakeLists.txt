flapsim_test(io_tests SOURCES vtk_test.cpp csv_test.cpp checkpoint_test.cpp LIBS flapsim::io)
