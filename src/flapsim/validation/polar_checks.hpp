// Case polar: the XFOIL polar reader and the interpolation of polar/tabulated.hpp, checked on a
// set of tables and on malformed files, and the thin-airfoil polar:
//   1. at every table node the interpolation returns the tabulated C_L, C_D, C_M (round-off);
//   2. between nodes it is continuous: no change between samples 1e-3 deg apart exceeds the
//      largest slope a monotone cubic can have (3 x the largest tabulated secant) times the step;
//   3. halfway in ln Re between two tables it is the mean of the two tables;
//   4. the missing point of the AS6092 Re 1e5 table (alpha -7 deg) is interpolated across;
//   5. lookups beyond the table are counted, exactly as many as were made, and the extension
//      starts at the edge value;
//   6. every malformed file gives an InputError naming the file, the line and the problem;
//   7. the thin-airfoil polar is 2 pi (alpha - alpha0).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "flapsim/polar/tabulated.hpp"

namespace flapsim::validation {

struct PolarCheckSpec {
  std::string malformed_dir;  ///< folder of the malformed example files (tests/polar/data)
  double thin_alpha0 = 0.0;   ///< rad, zero-lift angle of the thin-airfoil check
};

struct PolarCheck {
  long nodes_checked = 0;
  double node_max_abs_error = 0;        ///< check 1 (coefficients, -)
  double continuity_ratio = 0;          ///< check 2: largest change / bound
  double ln_re_midpoint_max_error = 0;  ///< check 3 (C_L)
  bool gap_checked = false;             ///< check 4 applies (the first table is the Re 1e5 one)
  double gap_cl = 0, gap_outside = 0;   ///< C_L at -7 deg, its distance outside the two rows
  long extension_counted = 0, extension_issued = 0, re_below_counted = 0;  ///< check 5
  double extension_edge_jump = 0;                                          ///< C_L
  int malformed_detected = 0, malformed_total = 0;                         ///< check 6
  std::map<std::string, std::string> malformed_messages;  ///< file -> the error it gave
  double thin_airfoil_max_error = 0;                      ///< check 7 (C_L)
  std::vector<double> curve_re;  ///< the tabulated Re and the ln-Re midpoints, ascending
  std::map<std::string, std::string> reference;  ///< metric -> the bound it is held to
  bool passed = false;  ///< all seven checks within their bounds (polar_checks.cpp)
};

/// Runs the seven checks on P (its usage counts advance).
PolarCheck check_polar(const polar::TabulatedPolar& P, const PolarCheckSpec& spec);

}  // namespace flapsim::validation
