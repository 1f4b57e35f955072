// Small functions shared by the scenario kinds in this folder: data-file look-up, comma lists.
#pragma once

#include <string>
#include <vector>

namespace flapsim::cases {

/// Resolves a data file named in a scenario (e.g. "data/airfoils/as6092_Re180k_N9.pol"): an
/// absolute path or one that exists from the working directory is kept; otherwise it is looked
/// up under $FLAPSIM_HOME, then in the source tree flapsim was built from.
std::string data_path(const std::string& p);

/// Splits "a, b,c" into {"a", "b", "c"} (blanks trimmed, empty items dropped).
std::vector<std::string> split_commas(const std::string& s);

}  // namespace flapsim::cases
