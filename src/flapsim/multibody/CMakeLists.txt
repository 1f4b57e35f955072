flapsim_module(multibody
  SOURCES model.cpp state.cpp kinematics.cpp dynamics.cpp energy.cpp integrator.cpp samples.cpp
  DEPS flapsim::core Eigen3::Eigen)
