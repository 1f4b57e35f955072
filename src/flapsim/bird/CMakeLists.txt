flapsim_module(bird
  SOURCES anatomy.cpp gait.cpp bird.cpp power.cpp mjcf.cpp
  DEPS flapsim::multibody flapsim::core Eigen3::Eigen)
