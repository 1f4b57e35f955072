flapsim_module(core SOURCES error.cpp DEPS Eigen3::Eigen)
