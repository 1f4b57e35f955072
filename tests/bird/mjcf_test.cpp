// MJCF export: structure of the XML (bodies, joints, masses).
#include "flapsim/bird/mjcf.hpp"

#include <regex>

#include <gtest/gtest.h>

namespace fb = flapsim::bird;

namespace {
int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}
}  // namespace

TEST(Mjcf, RigidSkeletonHasSevenBodiesAndEighteenJoints) {
  fb::BirdSpec spec;
  spec.feathers = true;  // feathers present in the model, omitted in the export
  const std::string x = fb::to_mjcf(fb::build_bird(spec));
  EXPECT_EQ(count(x, "<body "), 7);
  EXPECT_EQ(count(x, "<joint "), 18);
  EXPECT_EQ(count(x, "type=\"slide\""), 3);
  EXPECT_EQ(count(x, "type=\"hinge\""), 15);
  EXPECT_EQ(count(x, "p3"), 0);
  // Total mass written = 1.2 kg.
  std::regex re("mass=\"([0-9.eE+-]+)\"");
  double total = 0;
  for (auto it = std::sregex_iterator(x.begin(), x.end(), re); it != std::sregex_iterator(); ++it)
    total += std::stod((*it)[1]);
  EXPECT_NEAR(total, 1.2, 1e-14);
  // The left shoulder is turned by π about Y.
  EXPECT_NE(x.find("name=\"left_arm\" pos=\"0.19 -0.0541 0\" quat=\"0 0 1 0\""), std::string::npos);
}

TEST(Mjcf, FreeJointOption) {
  fb::BirdSpec spec;
  spec.feathers = false;
  fb::MjcfOptions o;
  o.free_joint = true;
  const std::string x = fb::to_mjcf(fb::build_bird(spec), o);
  EXPECT_EQ(count(x, "<freejoint"), 1);
  EXPECT_EQ(count(x, "<joint "), 12);
}
