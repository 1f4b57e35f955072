flapsim_test(bird_tests
  SOURCES gait_test.cpp anatomy_test.cpp bird_test.cpp mjcf_test.cpp
  LIBS flapsim::bird)
# The verification runs of the bird's validation cases (src/flapsim/validation/bird_checks.hpp).
if(TARGET flapsim::validation)
  flapsim_test(bird_checks_tests SOURCES checks_test.cpp LIBS flapsim::bird flapsim::validation)
endif()

# Optional cross-check against MuJoCo (Debian: libmujoco-dev): load our MJCF and compare the
# mass matrix. Built only when the library is installed.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  flapsim_test(bird_mujoco_tests SOURCES mujoco_test.cpp LIBS flapsim::bird ${MUJOCO_LIBRARY})
  target_include_directories(bird_mujoco_tests PRIVATE ${MUJOCO_INCLUDE_DIR})
endif()
