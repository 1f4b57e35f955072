flapsim_test(geometry_tests
  SOURCES polyline_test.cpp wing_contour_test.cpp lifting_line_test.cpp line_motion_test.cpp
          force_transfer_test.cpp body_drag_test.cpp
  LIBS flapsim::geometry)
