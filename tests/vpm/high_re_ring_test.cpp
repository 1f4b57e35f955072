// High Reynolds number ring (case high-re-ring, here over 20 core turnover times): Re =
// Gamma/nu = 2e5 with air's viscosity on a grid of 2.6 cm, perturbed: no NaN, no growth, the
// kinetic energy never rising by more than the case's tolerance (validation/vortex_ring.hpp).
#include <gtest/gtest.h>

#include "flapsim/validation/vortex_ring.hpp"

using namespace flapsim::validation;

TEST(HighReRing, FilterRegularisationKeepsItBounded) {
  HighReCase c;
  c.base.regularisation = flapsim::vpm::Regularisation::Filter;  // docs/VALIDATION.md, "VPM"
  c.base.filter_sigma = 0.25;
  c.base.filter_interval = 1;
  const HighReResult r = run_high_re_ring(c);
  EXPECT_TRUE(r.finite);
  EXPECT_LT(r.max_energy_rise, c.energy_rise_tolerance);
  EXPECT_LE(r.energy_change, 0.0);  // overall it can only lose energy
  EXPECT_TRUE(r.passed);
  EXPECT_LT(r.max_vorticity_ratio, 1.5);  // no blow-up of the peak
  EXPECT_GT(r.h, 0.01);                   // "a grid spacing of a few centimetres"
}
