# Airfoil polars: XFOIL polar files, interpolation in alpha and Re, counted extension beyond the
# table, analytic thin-airfoil polar (docs/polar.md). Depends on core only.
flapsim_module(polar SOURCES polar.cpp xfoil_file.cpp tabulated.cpp extension.cpp thin_airfoil.cpp
  separation.cpp
  DEPS flapsim::core)
