flapsim_test(liftingline_tests SOURCES biot_savart_test.cpp sheet_test.cpp solve_test.cpp
  elliptic_test.cpp LIBS flapsim::liftingline)
