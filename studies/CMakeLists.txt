# Studies: programs that compute numbers and figures for the docs (README.md). They are built
# with the project but are not tests: ctest does not run them. Both use the synthetic wings of
# the geometry tests (tests/geometry/synthetic_wing.hpp).
if(NOT TARGET flapsim::geometry)
  return()
endif()

# The CSV that tools/plot_geometry.py draws (docs/geometry.md).
add_executable(geometry_figure_csv geometry_figure_csv.cpp)
target_link_libraries(geometry_figure_csv PRIVATE flapsim_options flapsim::geometry)
target_include_directories(geometry_figure_csv PRIVATE ${PROJECT_SOURCE_DIR}/tests/geometry)

# The literal appendix-C relaxation on the synthetic wings (docs/geometry.md).
add_executable(geometry_appendix_c_study appendix_c_study.cpp)
target_link_libraries(geometry_appendix_c_study PRIVATE flapsim_options flapsim::geometry)
target_include_directories(geometry_appendix_c_study PRIVATE ${PROJECT_SOURCE_DIR}/tests/geometry)
