flapsim_test(coupling_tests SOURCES coupling_test.cpp LIBS flapsim::coupling TIMEOUT 300)
