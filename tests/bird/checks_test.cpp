// The verification runs of the bird (validation/bird_checks.hpp): momentum conservation of the
// free-floating bird, feather spreading, power balance; judged with the cases' verdicts.
#include <cmath>

#include <gtest/gtest.h>

#include "flapsim/bird/bird.hpp"
#include "flapsim/validation/bird_checks.hpp"

namespace fb = flapsim::bird;
namespace val = flapsim::validation;
using flapsim::kDegToRad;

namespace {
fb::GaitParams fig6() {
  return {5 * kDegToRad, 2 * kDegToRad, 60 * kDegToRad, 30 * kDegToRad, 4.0};
}
}  // namespace

// Acceptance: free-floating bird, no gravity, no damping on the skeleton, wings on the gait:
// linear momentum stays zero and angular momentum is conserved over 2 periods, within the
// tolerance of the case multibody-momentum (val::kMomentumTolerance). The momenta are invariants
// of the exact dynamics; RK4 keeps them to O(dt⁴): with 2000 steps per period (ω dt = 0.0126)
// the drift is ~1e-11 relative.
TEST(BirdMomentum, ConservedByRigidSkeleton) {
  const val::MomentumReport r =
      val::momentum_check(fb::AnatomySpec::ibis(), fig6(), false, 2, 2000);
  EXPECT_LT(r.rel_linear(), val::kMomentumTolerance);
  EXPECT_LT(r.rel_angular(), val::kMomentumTolerance);
  EXPECT_GT(r.body_travel, 1e-3);  // the body does recoil: the test is not vacuous
  EXPECT_TRUE(val::passed(r));
}

TEST(BirdMomentum, ConservedWithFeathersAndTendons) {
  const val::MomentumReport r = val::momentum_check(fb::AnatomySpec::ibis(), fig6(), true, 2, 2000);
  EXPECT_LT(r.rel_linear(), val::kMomentumTolerance);
  EXPECT_LT(r.rel_angular(), val::kMomentumTolerance);
  EXPECT_TRUE(val::passed(r));
}

// Acceptance: over a gait period the feather tips keep their order along the trailing edge
// (each tip lies beyond its inner neighbour's in the direction of their roots), neighbouring
// shafts never cross (positive distance in the wing plane) and p3 stays aligned with the hand.
TEST(BirdFeathers, SpreadInOrderAndP3AlignedOverAPeriod) {
  const val::SpreadReport r = val::feather_spread_check(fb::AnatomySpec::ibis(), fig6(), 2, 1000);
  for (int k = 0; k + 1 < fb::kFeathers; ++k)
    EXPECT_GT(r.min_tip_order[k], 0.0) << fb::feather_name(k) << "-" << fb::feather_name(k + 1);
  EXPECT_GT(r.min_shaft_distance, 0.0);
  EXPECT_LT(r.max_p3_misalignment, 1e-12);  // rigid: round-off only
  EXPECT_TRUE(val::passed(r));              // the case's verdict on the same numbers
  EXPECT_LT(r.settle_rate, 1e-9);
}

// Energy balance over a period with the feathers (body fixed, no gravity): the mean joint power
// (eq. 7) equals the mean power dissipated by the feather dampers. Measured relative error
// 4e-7 at 400 steps per period, 2e-9 at 1600 (RK4 + trapezoidal averaging, O(dt⁴) here since
// the integrand is periodic); 800 steps and 1e-6 relative leave a margin of ~40.
TEST(BirdPower, MeanJointPowerEqualsFeatherDissipation) {
  const val::PowerBalanceReport r =
      val::power_balance_check(fb::AnatomySpec::ibis(), fig6(), 2, 800);
  EXPECT_GT(r.P_diss_mean, 1.0);  // the dampers do work: the check is not vacuous
  EXPECT_LT(r.rel_error(), 1e-6) << r.P_mean << " vs " << r.P_diss_mean;
}

// The momentum drift is RK4's discretisation error: halving dt divides it by ~16 (measured
// 1.42e-9, 8.9e-11, 5.5e-12 at 250, 500, 1000 steps per period: order 4.00, 4.00).
TEST(BirdMomentum, DriftConvergesAtFourthOrder) {
  const auto a = fb::AnatomySpec::ibis();
  const val::MomentumReport c = val::momentum_check(a, fig6(), false, 2, 250);
  const val::MomentumReport f = val::momentum_check(a, fig6(), false, 2, 500);
  EXPECT_GE(std::log2(c.rel_linear() / f.rel_linear()), 4.0 - 0.3);
  EXPECT_GE(std::log2(c.rel_angular() / f.rel_angular()), 4.0 - 0.3);
}
