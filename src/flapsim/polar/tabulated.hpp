// A polar from XFOIL tables at several Reynolds numbers (paper section 2.2; AS6092 in
// data/airfoils/).
//
// Interpolation: in each table, a monotone piecewise-cubic Hermite interpolant in alpha through
// its own nodes (Fritsch & Carlson 1980, SIAM J. Numer. Anal. 17: node slopes by the weighted
// harmonic mean of the neighbouring secants, zero where the secants change sign, zero at the two
// table ends). It returns every tabulated value, never leaves the range of the two node values
// of an interval (no overshoot at the AS6092 jump near -3 deg), and is C1: the lifting line's
// Newton solve needs a continuous dC_L/dalpha (a piecewise-linear table has a jump of the slope
// at every node, where Newton cycles between pieces; docs/coupling.md). A missing alpha is just
// a wider interval; the table is used as is, never replaced by a fitted slope. The zero end
// slopes make the join to the extension C1 too (its blend starts with zero slope).
// Between the two tables that bracket Re, linear in ln(Re) (section
// properties vary roughly with powers of Re, so ln Re is the natural variable). At a tabulated
// Re the table is returned exactly.
// Beyond a table's alpha range: the extension of extension.hpp (flat-plate blend by default,
// or the held edge), counted. Re below the
// smallest / above the largest tabulated Re: the edge table is used (no extrapolation in Re),
// counted as re_below / re_above.
#pragma once

#include <string>
#include <vector>

#include "flapsim/polar/extension.hpp"
#include "flapsim/polar/polar.hpp"
#include "flapsim/polar/xfoil_file.hpp"

namespace flapsim::polar {

class TabulatedPolar final : public Polar {
 public:
  /// tables: one per Re, any order; InputError if two share a Re or if Mach or Ncrit differ
  /// between them (a mixed set), naming the files.
  explicit TabulatedPolar(std::vector<XfoilPolar> tables, FlatPlateExtension ext = {});

  /// The tables, sorted by Re.
  const std::vector<XfoilPolar>& tables() const { return tables_; }
  const FlatPlateExtension& extension() const { return ext_; }
  double re_min() const { return tables_.front().re; }
  double re_max() const { return tables_.back().re; }
  std::string describe() const override;

 private:
  Lookup lookup(double alpha, double re) const override;
  /// One table at alpha (rad); side = -1/0/+1 for below/inside/above its alpha range.
  Coefficients table_at(std::size_t k, double alpha, int& side) const;

  /// Node slopes dC/dalpha (per rad) of one table's interpolant.
  struct Slopes {
    std::vector<double> cl, cd, cm;
  };

  std::vector<XfoilPolar> tables_;
  std::vector<Slopes> slopes_;
  std::vector<double> cd0_;  ///< smallest C_D of each table (for the extension)
  FlatPlateExtension ext_;
};

/// Reads the files (read_xfoil_polar) and builds the polar.
TabulatedPolar load_tabulated_polar(const std::vector<std::string>& paths,
                                    FlatPlateExtension ext = {});

}  // namespace flapsim::polar
