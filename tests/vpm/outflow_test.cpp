// Outflow zone (case outflow): a ring blown through the downstream end by the free stream
// leaves, nothing grows afterwards, nothing is reflected upstream; the bounds are the case's
// (validation/outflow.hpp).
#include <gtest/gtest.h>

#include "flapsim/validation/outflow.hpp"

using namespace flapsim::validation;

TEST(Outflow, RingLeavesThroughTheOutletWithoutReflection) {
  OutflowCase c;
  const OutflowResult r = run_outflow(c);
  EXPECT_LT(r.impulse_remaining, c.impulse_remaining_max);
  EXPECT_LT(r.energy_remaining, 0.01);  // and its energy with it
  // Nothing grows: after the exit the remainder's impulse never rises above its running
  // minimum (measured 0: it decays monotonically since the zone damps curl(f u), which keeps
  // omega solenoidal), and neither does its energy.
  EXPECT_LT(r.impulse_rise_after_exit, c.impulse_rise_max);
  EXPECT_LT(r.energy_rise_after_exit, c.energy_rise_max);
  // No reflection: what is left upstream of the zone is a small share of the initial peak.
  EXPECT_LT(r.upstream_max_vorticity, c.upstream_vorticity_max);
  EXPECT_TRUE(r.passed);
}
