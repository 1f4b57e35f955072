flapsim_test(geometry_tests
  SOURCES polyline_test.cpp wing_contour_test.cpp lifting_line_test.cpp line_motion_test.cpp
          force_transfer_test.cpp body_drag_test.cpp
  LIBS flapsim::geometry)

# Writes the CSV that tools/plot_geometry.py draws (docs/geometry.md); not a test.
add_executable(geometry_figure_csv geometry_figure_csv.cpp)
target_link_libraries(geometry_figure_csv PRIVATE flapsim_options flapsim::geometry)

# The literal appendix-C relaxation on the synthetic wings (docs/geometry.md); not a test.
add_executable(geometry_appendix_c_study appendix_c_study.cpp)
target_link_libraries(geometry_appendix_c_study PRIVATE flapsim_options flapsim::geometry)
