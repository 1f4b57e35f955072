# Immersed lifting line (paper section 2.2, appendix B; docs/liftingline.md). Knows polylines
# and polars, no bird and no flow solver: it takes sampled
# velocities and returns the vorticity to bind and shed as particle lists.
flapsim_module(liftingline SOURCES line.cpp biot_savart.cpp sheet.cpp solve.cpp prescribed_wake.cpp planform.cpp
  DEPS flapsim::polar flapsim::core OpenMP::OpenMP_CXX)
