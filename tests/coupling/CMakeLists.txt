flapsim_test(coupling_tests SOURCES coupling_test.cpp angle_of_attack_test.cpp run_test.cpp follow_test.cpp body_motion_test.cpp checkpoint_test.cpp LIBS flapsim::coupling TIMEOUT 300)
