# flapsim::geometry: wing contour, lifting-line extraction, line-point motion, force transfer to
# the feathers and body drag (paper section 2.3, eq. 5, appendix C). Points and polylines in,
# points and loads out: it knows no multibody and no flow (DESIGN.md).
flapsim_module(geometry
  SOURCES polyline.cpp wing_contour.cpp lifting_line.cpp line_motion.cpp force_transfer.cpp
          body_drag.cpp
  DEPS flapsim::core Eigen3::Eigen)
