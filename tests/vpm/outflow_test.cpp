// Outflow zone (issue 4 acceptance): a ring blown through the downstream end by the free
// stream leaves less than 1% of its impulse, nothing grows afterwards, no reflection upstream.
#include <gtest/gtest.h>

#include "flapsim/vpm/validation.hpp"

using namespace flapsim::vpm;

TEST(Outflow, RingLeavesThroughTheOutletWithoutReflection) {
  OutflowCase c;
  const OutflowResult r = run_outflow(c);
  EXPECT_LT(r.impulse_remaining, 0.01);  // issue 4: < 1% of the impulse remains
  EXPECT_LT(r.energy_remaining, 0.01);
  // Nothing grows: after the exit (|I| < 1% I_0) the remainder's impulse never rises above its
  // running minimum by more than 0.5% of I_0 (half the exit threshold; measured 0: it decays
  // monotonically since the zone damps curl(f u), which keeps omega solenoidal; with the former
  // particle damping the reprojection re-closed the cut vortex lines and it rose 0.45%), and its
  // energy never rises by 1e-4 E_0.
  EXPECT_LT(r.impulse_rise_after_exit, 0.005);
  EXPECT_LT(r.energy_rise_after_exit, 1e-4);
  // No reflection: what is left upstream of the zone is below 1% of the initial peak.
  EXPECT_LT(r.upstream_max_vorticity, 0.01);
}
