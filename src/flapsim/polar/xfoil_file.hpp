// Reading XFOIL's saved-polar text format (the file PACC writes; XFOIL 6.9x).
//
// Layout accepted (blank lines anywhere in the header are ignored):
//         XFOIL         Version 6.99
//  Calculated polar for: <airfoil name>
//  1 1 Reynolds number fixed          Mach number fixed
//  xtrf =   1.000 (top)        1.000 (bottom)
//  Mach =   0.000     Re =     0.100 e 6     Ncrit =   9.000  9.000
//    alpha    CL        CD       CDp       CM     Top_Xtr  Bot_Xtr  Top_Itr  Bot_Itr
//   ------ -------- --------- --------- -------- -------- -------- -------- --------
//   -10.000  -0.3828   0.12676   0.12022  -0.0101   1.0000   0.0557   1.0000  91.6113
// The columns are found by name in the column-header line (alpha, CL, CD, CM required), so the
// 7-column files of older versions read too. Every data row must have as many numbers as there
// are column names. Alpha must be strictly monotonic (an `ASEQ 0 -10` sweep is decreasing; it is
// stored increasing). Only fixed-Re polars (type 1) are accepted. A missing alpha (a point XFOIL
// did not converge) is just a gap between neighbouring rows.
//
// Any problem is an InputError whose where() is "file:line".
#pragma once

#include <string>
#include <vector>

namespace flapsim::polar {

/// One XFOIL polar: a single Reynolds number. Angles in rad, sorted increasing.
struct XfoilPolar {
  std::string file;     ///< where it came from (path or the name given to parse_xfoil_polar)
  std::string airfoil;  ///< "Calculated polar for:" text
  double re = 0;        ///< chord Reynolds number
  double mach = 0;
  double ncrit = 0;           ///< transition parameter (top surface value)
  std::vector<double> alpha;  ///< rad, strictly increasing
  std::vector<double> cl, cd, cm;
  std::vector<int> line;  ///< source line number of each row (1-based)
};

/// Parses the text of a polar file; `name` is used in error messages (usually the path).
XfoilPolar parse_xfoil_polar(const std::string& text, const std::string& name);
/// Reads and parses a file; InputError if it cannot be opened.
XfoilPolar read_xfoil_polar(const std::string& path);

}  // namespace flapsim::polar
