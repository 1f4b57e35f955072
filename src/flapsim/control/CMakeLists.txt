# flapsim::control: the identified linear flight model and its closed loop (paper sections
# 4.2-4.3): period averaging (eq. 7), sensitivity matrix by regression (eq. 8), allocation
# through its pseudo-inverse with pitch compensation (eq. 10-11), PI/PID controllers with
# critically damped pole placement (eq. 12-16), trim and minimum-power equilibrium search,
# the fixed-body trim controller that corrects the gait period by period.
# Knows no solver: forces and gait parameters come in as numbers (DESIGN.md).
flapsim_module(control
  SOURCES period_average.cpp sensitivity.cpp allocation.cpp pid.cpp longitudinal.cpp
          equilibrium.cpp trim_controller.cpp
  DEPS flapsim::core Eigen3::Eigen)
