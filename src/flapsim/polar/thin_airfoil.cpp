#include "flapsim/polar/thin_airfoil.hpp"

#include <cstdio>

#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"

namespace flapsim::polar {

ThinAirfoilPolar::ThinAirfoilPolar(ThinAirfoil p) : p_(p) {
  FLAPSIM_CHECK(p_.cd0 >= 0, "thin-airfoil polar: cd0 must be >= 0");
  FLAPSIM_CHECK(p_.alpha_valid > 0, "thin-airfoil polar: alpha_valid must be > 0");
}

Polar::Lookup ThinAirfoilPolar::lookup(double alpha, double /*re*/) const {
  Lookup l;
  const double d = alpha - p_.alpha0;
  l.c.cl = p_.cl_alpha * d;
  l.c.cd = p_.cd0;
  l.c.cm = p_.cm0;
  if (d < -p_.alpha_valid) l.alpha_side = -1;
  if (d > p_.alpha_valid) l.alpha_side = 1;
  l.c.alpha_extended = l.alpha_side != 0;
  return l;
}

std::string ThinAirfoilPolar::describe() const {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "thin airfoil: CL = %.4f (alpha - %.3f deg), CD = %.4g, CM = %.4g (linear; "
                "counted beyond +-%.1f deg)",
                p_.cl_alpha, p_.alpha0 * kRadToDeg, p_.cd0, p_.cm0, p_.alpha_valid * kRadToDeg);
  return buf;
}

}  // namespace flapsim::polar
