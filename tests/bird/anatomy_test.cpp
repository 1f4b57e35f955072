// Anatomy spec: masses, inertias and lengths of appendix A / sections 3 and 4.1.
#include "flapsim/bird/anatomy.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "flapsim/core/error.hpp"

namespace fb = flapsim::bird;
using flapsim::kPi;

TEST(Anatomy, IbisDefaultsAreAppendixA) {
  const fb::AnatomySpec a = fb::AnatomySpec::ibis();
  EXPECT_DOUBLE_EQ(a.l_arm, 0.134);
  EXPECT_DOUBLE_EQ(a.l_forearm, 0.162);
  EXPECT_DOUBLE_EQ(a.l_hand, 0.084);
  const double L[fb::kFeathers] = {0.25, 0.275, 0.25, 0.225, 0.2, 0.175, 0.15};
  for (int i = 0; i < fb::kFeathers; ++i) EXPECT_DOUBLE_EQ(a.feathers[i].length, L[i]);
  const double K[6] = {100, 100, 100, 100, 200, 300};
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(a.K_tendon[i], K[i]);
  EXPECT_DOUBLE_EQ(a.K_s4s4, 500.0);
  EXPECT_DOUBLE_EQ(a.L0_s4s4, 0.05);
  EXPECT_DOUBLE_EQ(a.K_camber, 8.0);
  EXPECT_DOUBLE_EQ(a.C_camber, 0.04);
  EXPECT_DOUBLE_EQ(a.C_spread, 0.04);
  EXPECT_NO_THROW(fb::validate(a));
}

TEST(Anatomy, BodyEllipsoidHasThePapersFrontalArea) {
  const fb::AnatomySpec a = fb::AnatomySpec::ibis();
  const flapsim::Vec3 s = fb::body_semi_axes(a);
  EXPECT_NEAR(kPi * s.y() * s.z(), 9.19e-3, 1e-15);
  EXPECT_DOUBLE_EQ(2 * s.x(), a.body_length);  // the bird's length along X
  const flapsim::Mat3 I = fb::body_inertia(a);
  EXPECT_NEAR(I(0, 0), a.body_mass / 5 * 2 * s.y() * s.y(), 1e-15);
  EXPECT_GT(I(1, 1), I(0, 0));  // prolate along X
}

TEST(Anatomy, WingMassSplitByLengthSumsToWingMass) {
  const fb::AnatomySpec a = fb::AnatomySpec::ibis();
  const double m = fb::bone_mass(a, fb::Bone::Arm) + fb::bone_mass(a, fb::Bone::Forearm) +
                   fb::bone_mass(a, fb::Bone::Hand);
  EXPECT_NEAR(m, 0.05, 1e-15);
  EXPECT_NEAR(fb::bone_mass(a, fb::Bone::Forearm), 0.05 * 0.162 / 0.38, 1e-15);
  // Cylinder about its CoM: transverse m(3r² + l²)/12, axial m r²/2 (axis Y).
  const flapsim::Mat3 I = fb::bone_inertia(a, fb::Bone::Arm);
  const double ma = fb::bone_mass(a, fb::Bone::Arm), r = a.bone_radius;
  EXPECT_NEAR(I(0, 0), ma * (3 * r * r + 0.134 * 0.134) / 12, 1e-15);
  EXPECT_NEAR(I(1, 1), ma * r * r / 2, 1e-15);
}

TEST(Anatomy, PigeonHasSection41Lengths) {
  const fb::AnatomySpec p = fb::AnatomySpec::pigeon();
  EXPECT_DOUBLE_EQ(p.l_arm, 0.0454);
  EXPECT_DOUBLE_EQ(p.l_forearm, 0.0549);
  EXPECT_DOUBLE_EQ(p.l_hand, 0.0336);
  EXPECT_NEAR(p.feathers[fb::kP3].length, 0.20, 1e-15);
  EXPECT_NEAR(p.feathers[fb::kP2].length, 0.275 * 0.8, 1e-15);
  EXPECT_NO_THROW(fb::validate(p));
}

TEST(Anatomy, ForearmTwistIsUniformPronation) {
  const fb::AnatomySpec a = fb::AnatomySpec::ibis();
  EXPECT_DOUBLE_EQ(fb::forearm_twist(a, 0.0, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(fb::forearm_twist(a, a.l_forearm, 0.1), 0.1);
  EXPECT_DOUBLE_EQ(fb::forearm_twist(a, 0.5 * a.l_forearm, 0.1), 0.05);
}

TEST(Anatomy, RejectsBadValues) {
  fb::AnatomySpec a = fb::AnatomySpec::ibis();
  a.feathers[fb::kS2].position = 1.5;
  EXPECT_THROW(fb::validate(a), flapsim::InputError);
  a = fb::AnatomySpec::ibis();
  a.feathers[fb::kP3].rest_spread = 0.0;
  EXPECT_THROW(fb::validate(a), flapsim::InputError);
  a = fb::AnatomySpec::ibis();
  a.C_spread = 0.0;
  EXPECT_THROW(fb::validate(a), flapsim::InputError);
}
