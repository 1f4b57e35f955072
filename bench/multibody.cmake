# multibody: hybrid-dynamics evaluation of the 18-coordinate two-arm skeleton and of the same
# tree with 2x6 massless spring/damper flaps (2 rotations each), one core.
flapsim_bench(multibody_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/multibody_bench.cpp LIBS flapsim::multibody)
