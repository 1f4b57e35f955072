flapsim_test(multibody_tests
  SOURCES model_test.cpp kinematics_test.cpp dynamics_test.cpp massless_test.cpp
          conservation_test.cpp analytic_test.cpp conditioning_test.cpp
  LIBS flapsim::multibody
  TIMEOUT 300)
# The experiments of the multibody validation cases (src/flapsim/validation/multibody_checks.hpp).
if(TARGET flapsim::validation)
  flapsim_test(multibody_checks_tests SOURCES checks_test.cpp
    LIBS flapsim::multibody flapsim::validation)
endif()

# Optional cross-check against MuJoCo (Debian: libmujoco-dev).
find_path(FLAPSIM_MUJOCO_INCLUDE mujoco/mujoco.h)
find_library(FLAPSIM_MUJOCO_LIB mujoco)
if(FLAPSIM_MUJOCO_INCLUDE AND FLAPSIM_MUJOCO_LIB)
  flapsim_test(multibody_mujoco_tests SOURCES mujoco_test.cpp
    LIBS flapsim::multibody ${FLAPSIM_MUJOCO_LIB})
  target_include_directories(multibody_mujoco_tests PRIVATE ${FLAPSIM_MUJOCO_INCLUDE})
endif()
