# flapsim::wake: analysis of the VPM wake (paper section 5.1, appendix D): the control-volume
# force of Noca's impulse equation (eq. 17) and the frozen-wake picture (figure 12). Reads the
# grid fields of vpm; knows no bird and no lifting line (DESIGN.md, docs/DESIGN.md departures).
flapsim_module(wake SOURCES control_volume.cpp frozen_wake.cpp DEPS flapsim::vpm_poisson flapsim::core Eigen3::Eigen)
