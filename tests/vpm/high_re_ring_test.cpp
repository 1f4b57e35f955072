// High Reynolds number ring (issue 4 acceptance): Re = Gamma/nu = 2e5 with air's viscosity on
// a grid of 2.6 cm, perturbed, over many core turnover times: no NaN, no growth, kinetic energy
// never rising by more than 0.5% (nothing forces it).
#include <gtest/gtest.h>

#include "flapsim/vpm/validation.hpp"

using namespace flapsim::vpm;

TEST(HighReRing, FilterRegularisationKeepsItBounded) {
  HighReCase c;
  c.base.regularisation = Regularisation::Filter;  // sigma 0.25 every step (docs/validation/vpm.md)
  c.base.filter_sigma = 0.25;
  c.base.filter_interval = 1;
  const HighReResult r = run_high_re_ring(c);
  EXPECT_TRUE(r.finite);
  EXPECT_LT(r.max_energy_rise, 0.005);    // issue 4: never rising by more than 0.5%
  EXPECT_LE(r.energy_change, 0.0);        // overall it can only lose energy
  EXPECT_LT(r.max_vorticity_ratio, 1.5);  // no blow-up of the peak
  EXPECT_GT(r.h, 0.01);                   // "a grid spacing of a few centimetres"
}
