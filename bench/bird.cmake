# bird: hybrid-dynamics evaluation of the real bird (rigid 18-coordinate skeleton, and the whole
# bird with its 2x6 compliant feathers and 13 tendons), one core; one RK4 step; gait evaluation.
flapsim_bench(bird_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/bird_bench.cpp LIBS flapsim::bird)
