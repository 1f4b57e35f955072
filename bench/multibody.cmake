# multibody: hybrid-dynamics evaluation of the 18-coordinate two-arm skeleton and of the same
# tree with 2x6 massless vanes (2 rotations each), one core. When Debian's libmujoco-dev is
# installed, the same 18-coordinate tree's mj_forward is timed in the same run as the anchor.
flapsim_bench(multibody_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/multibody_bench.cpp
  LIBS flapsim::multibody)
find_path(FLAPSIM_MUJOCO_INCLUDE mujoco/mujoco.h)
find_library(FLAPSIM_MUJOCO_LIB mujoco)
if(FLAPSIM_MUJOCO_INCLUDE AND FLAPSIM_MUJOCO_LIB)
  target_include_directories(multibody_bench PRIVATE ${FLAPSIM_MUJOCO_INCLUDE})
  target_link_libraries(multibody_bench PRIVATE ${FLAPSIM_MUJOCO_LIB})
  target_compile_definitions(multibody_bench PRIVATE FLAPSIM_HAVE_MUJOCO=1)
endif()
target_include_directories(multibody_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../tests/multibody)
