// ModelBuilder: validation of bad models (messages name the frame or coordinate).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "flapsim/core/error.hpp"
#include "flapsim/multibody/model.hpp"

using namespace flapsim;
using namespace flapsim::multibody;
using ::testing::HasSubstr;

TEST(ModelBuilder, NumbersCoordinatesInFrameOrderSkippingFixed) {
  ModelBuilder b;
  const int a = b.add_frame("a", -1, JointType::Rz);
  const int w = b.add_frame("weld", a, JointType::Fixed, Vec3(1, 0, 0));
  const int c = b.add_frame("c", w, JointType::Ty);
  b.set_body(c, 1.0, Vec3::Zero(), Mat3::Identity());
  const Model m = b.build();
  EXPECT_EQ(m.nq, 2);
  EXPECT_EQ(m.frames[w].coord, -1);
  EXPECT_EQ(m.frames[c].coord, 1);
  EXPECT_EQ(m.coord_index("c"), 1);
  EXPECT_EQ(m.reference_frame, c);
  EXPECT_DOUBLE_EQ(m.subtree_mass[a], 1.0);
}

TEST(ModelBuilder, RejectsFreeCoordinateWithoutMass) {
  ModelBuilder b;
  b.add_frame("empty", -1, JointType::Rx);
  EXPECT_THAT([&] { b.build(); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("'empty' is free but moves no mass")));
}

TEST(ModelBuilder, RejectsMasslessCoordinateWithMassOrWithoutDamping) {
  ModelBuilder b;
  const int f = b.add_frame("vane", -1, JointType::Rx);
  b.set_role(b.coord_of(f), Role::MasslessFirstOrder);
  EXPECT_THAT([&] { b.build(); }, ::testing::ThrowsMessage<InputError>(HasSubstr("C > 0")));
  b.set_joint_spring(b.coord_of(f), 1.0, 0.1);
  b.set_body(f, 0.1, Vec3::Zero(), Mat3::Identity() * 1e-3);
  EXPECT_THAT([&] { b.build(); }, ::testing::ThrowsMessage<InputError>(HasSubstr("carries mass")));
}

TEST(ModelBuilder, RejectsFreeCoordinateBelowMasslessOne) {
  ModelBuilder b;
  const int f = b.add_frame("vane", -1, JointType::Rx);
  b.set_role(b.coord_of(f), Role::MasslessFirstOrder);
  b.set_joint_spring(b.coord_of(f), 1.0, 0.1);
  b.add_frame("child", f, JointType::Ry);
  EXPECT_THAT([&] { b.build(); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("massless subtree of 'vane'")));
}

TEST(ModelBuilder, RejectsBadInputs) {
  ModelBuilder b;
  EXPECT_THROW(b.add_frame("x", 3, JointType::Rx), InputError);  // parent not earlier
  Mat3 mirror = Mat3::Identity();
  mirror(1, 1) = -1;
  EXPECT_THAT([&] { b.add_frame("m", -1, JointType::Rx, Vec3::Zero(), mirror); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("not a rotation")));
  const int f = b.add_frame("f", -1, JointType::Rx);
  EXPECT_THROW(b.set_body(f, -1.0, Vec3::Zero(), Mat3::Identity()), InputError);
  EXPECT_THROW(b.set_body(f, 1.0, Vec3::Zero(), -Mat3::Identity()), InputError);
  EXPECT_THROW(b.add_frame("f", -1, JointType::Rx), InputError);  // duplicate name
  EXPECT_THROW(b.set_joint_spring(b.coord_of(f), -1.0, 0.0), InputError);
}
