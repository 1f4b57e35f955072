// A polar from XFOIL tables at several Reynolds numbers (paper section 2.2; AS6092 in
// data/airfoils/).
//
// Interpolation: in each table, a monotone piecewise-cubic Hermite interpolant in alpha through
// its own nodes (Fritsch & Carlson 1980, SIAM J. Numer. Anal. 17: node slopes by the weighted
// harmonic mean of the neighbouring secants, zero where the secants change sign, zero at the two
// table ends). It returns every tabulated value, never leaves the range of the two node values
// of an interval (no overshoot at the AS6092 jump near -3 deg), and is C1: the lifting line's
// Newton solve needs a continuous dC_L/dalpha (a piecewise-linear table has a jump of the slope
// at every node, where Newton cycles between pieces; docs/polar.md). A missing alpha is just
// a wider interval; the table is used as is, never replaced by a fitted slope. The zero end
// slopes make the join to the extension C1 too (its blend starts with zero slope).
// Between the two tables that bracket Re, linear in ln(Re) (section
// properties vary roughly with powers of Re, so ln Re is the natural variable). At a tabulated
// Re the table is returned exactly.
// Beyond a table's alpha range: the extension of extension.hpp (flat-plate blend by default,
// or the held edge), counted. Re below the
// smallest / above the largest tabulated Re: the edge table is used (no extrapolation in Re),
// counted as re_below / re_above.
//
// Lift split for the separation lag (separation.hpp), per table: C_L,sep = the flat plate's
// (C_D90/2) sin 2 alpha; C_L,att = the table's own C_L up to the end of its linear range alpha_a,
// continued past it as  C_L(alpha_a) + (s_a/2) sin(2 min(alpha - alpha_a, pi/4))  (C1, rising
// to alpha_a + 45 deg, then held), s_a = the interpolant's slope at alpha_a. alpha_a is the
// largest node below C_L,max where the slope is still >= pi per rad (half the thin-airfoil
// slope; for AS6092 at Re 1.8e5: 9 deg, 3.9 per rad) and the continuation lies on or above the
// static C_L up to 90 deg (else the next node down; if none, C_L,max held). Then
//   f_st = (C_L - C_L,sep) / (C_L,att - C_L,sep), clipped to [0, 1],
// with all three linear in ln Re between tables like the coefficients. f_st = 1 below alpha_a
// (and on the negative side: the AS6092 tables' C_L rises monotonically there), falls to 0
// where the extension has become the flat plate (alpha_edge + blend), and the split gives back
// the static C_L exactly wherever the clipping is inactive (tests/polar/separation_test.cpp).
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
  /// alpha_a of table k (rad), the end of its linear range (see above).
  double attached_limit(std::size_t k) const { return attached_[k].alpha; }

 private:
  Lookup lookup(double alpha, double re) const override;
  /// One table at alpha (rad); side = -1/0/+1 for below/inside/above its alpha range.
  Coefficients table_at(std::size_t k, double alpha, int& side) const;
  LiftSplit split_lookup(double alpha, double re) const override;
  /// The tables that serve Re: j alone, or (blend) j and j + 1 with weight w on j + 1
  /// (linear in ln Re); side -1 / +1 when Re is below / above the tabulated range (edge table).
  struct ReBracket {
    std::size_t j = 0;
    bool blend = false;
    double w = 0;
    int side = 0;
  };
  ReBracket bracket(double re) const;
  /// C_L,att of table k at alpha (rad).
  double attached_cl(std::size_t k, double alpha) const;

  /// Node slopes dC/dalpha (per rad) of one table's interpolant.
  struct Slopes {
    std::vector<double> cl, cd, cm;
  };

  std::vector<XfoilPolar> tables_;
  std::vector<Slopes> slopes_;
  std::vector<double> cd0_;  ///< smallest C_D of each table (for the extension)
  /// End of each table's linear range (see above): alpha_a (rad), C_L there, slope (per rad).
  struct AttachedLimit {
    double alpha = 0, cl = 0, slope = 0;
  };
  std::vector<AttachedLimit> attached_;
  FlatPlateExtension ext_;
};

/// Reads the files (read_xfoil_polar) and builds the polar.
TabulatedPolar load_tabulated_polar(const std::vector<std::string>& paths,
                                    FlatPlateExtension ext = {});

}  // namespace flapsim::polar
