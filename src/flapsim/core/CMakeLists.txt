flapsim_module(core SOURCES error.cpp fault.cpp DEPS Eigen3::Eigen)
