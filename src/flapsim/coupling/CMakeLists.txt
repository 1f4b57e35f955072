# Bird-flow coupling (paper section 2.3, appendix C; DESIGN.md "coupling"): the step that turns
# the multibody wing into lifting lines, the lines' forces into feather loads, and hands the
# shed and bound vorticity to the VPM (step), and the runs built on it: the coupled run with its
# period means and diagnostics (run, resolution, control_volume, run_output) and the gait
# without air (gait_run). docs/coupling.md.
flapsim_module(coupling
  SOURCES wing_geometry.cpp step.cpp step_checkpoint.cpp resolution.cpp control_volume.cpp
          run_output.cpp run.cpp formation.cpp gait_run.cpp checkpoint.cpp
  DEPS flapsim::bird flapsim::liftingline flapsim::vpm flapsim::multibody flapsim::polar
       flapsim::geometry flapsim::control flapsim::wake flapsim::io flapsim::core Eigen3::Eigen)
