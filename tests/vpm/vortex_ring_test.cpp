// Vortex ring (case vortex-ring): a thin Gaussian-core ring (a/R = 0.2) travels over more than
// one radius at Saffman's speed; circulation and impulse are kept. The tolerances are the case's
// (validation/vortex_ring.hpp).
#include <gtest/gtest.h>

#include "flapsim/validation/vortex_flows.hpp"
#include "flapsim/validation/vortex_ring.hpp"

using namespace flapsim::validation;

TEST(VortexRing, SaffmanConstantIsExact) {
  // C = (1 + ln 2 - gamma_E)/2 = 0.5579657...: the "0.558" of Saffman (1970).
  EXPECT_NEAR(saffman_gaussian_constant(), 0.5579657, 1e-7);
}

TEST(VortexRing, TranslatesAtSaffmansSpeed) {
  RingCase c;  // R = 1, a = 0.2, inviscid, 1.1 R of travel, moving frame
  c.n = 56;    // a/h = 3.2 here (the validation case runs a/h = 3.7, n = 64)
  const RingResult r = run_vortex_ring(c);
  RecordProperty("speed_measured", std::to_string(r.speed_measured));
  RecordProperty("rel_error", std::to_string(r.rel_error));
  // The thin-core formula itself omits O((a/R)^2) terms, about -1% at a/R = 0.2 (Fukumoto &
  // Moffatt 2000); the rest is resolution: -1.4% at a/h = 3.7, -2.6% at a/h = 2.7
  // (docs/VALIDATION.md, "VPM").
  EXPECT_LT(std::fabs(r.rel_error), c.speed_tolerance)
      << "measured " << r.speed_measured << " ref " << r.speed_reference;
  EXPECT_GT(r.steps * c.dt * r.speed_reference, c.R);  // at least one radius of travel
  // Circulation (meridional half-plane) and linear impulse.
  EXPECT_LT(r.circulation_rel_change, c.conservation_tolerance);
  EXPECT_LT(r.impulse_rel_change, c.conservation_tolerance);
  EXPECT_TRUE(r.passed);
  EXPECT_LE(r.max_lcfl, 0.5);
}
