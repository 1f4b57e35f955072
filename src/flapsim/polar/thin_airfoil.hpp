// Analytic thin-airfoil polar for validation (thin-airfoil theory):
//   C_L = cl_alpha (alpha - alpha0),  cl_alpha = 2 pi by default;  C_D = cd0;  C_M = cm0.
// It is linear for every alpha (no stall). Lookups with |alpha - alpha0| > alpha_valid (where a
// real section would have stalled) are still linear but counted as alpha_below / alpha_above,
// so a run that leaves the range says so. Re is ignored (never counted).
#pragma once

#include "flapsim/polar/polar.hpp"

namespace flapsim::polar {

struct ThinAirfoil {
  double cl_alpha = 6.283185307179586;      ///< 1/rad
  double alpha0 = 0;                        ///< rad, zero-lift angle
  double cd0 = 0;                           ///< constant profile drag
  double cm0 = 0;                           ///< constant quarter-chord moment
  double alpha_valid = 0.2617993877991494;  ///< rad (15 deg): beyond this, lookups are counted
};

class ThinAirfoilPolar final : public Polar {
 public:
  explicit ThinAirfoilPolar(ThinAirfoil p = {});
  const ThinAirfoil& params() const { return p_; }
  std::string describe() const override;

 private:
  Lookup lookup(double alpha, double re) const override;
  ThinAirfoil p_;
};

}  // namespace flapsim::polar
