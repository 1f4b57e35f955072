flapsim_test(liftingline_tests SOURCES biot_savart_test.cpp sheet_test.cpp solve_test.cpp
  elliptic_test.cpp LIBS flapsim::liftingline)
# The lifting line on the VPM flow solver (only when the vpm module is built).
if(TARGET flapsim::vpm)
  flapsim_test(liftingline_vpm_tests SOURCES vpm_coupling_test.cpp
    LIBS flapsim::liftingline flapsim::vpm)
endif()
