# Bird-flow coupling (paper section 2.3, appendix C; DESIGN.md "coupling"): the time loop that
# turns the multibody wing into lifting lines, the lines' forces into feather loads, and hands
# the shed and bound vorticity to the VPM. docs/coupling.md.
flapsim_module(coupling SOURCES wing_geometry.cpp step.cpp
  DEPS flapsim::bird flapsim::liftingline flapsim::vpm flapsim::multibody flapsim::polar
       flapsim::geometry flapsim::core Eigen3::Eigen)
