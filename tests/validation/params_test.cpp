// The parameter groups of the bird kinds (cases/params.hpp): a scenario at its defaults builds
// exactly the built-in bird, gait relations and air; a key read into the model is the value
// the model uses; inconsistent keys are bad input naming the key.
#include <gtest/gtest.h>

#include "flapsim/cases/params.hpp"
#include "flapsim/core/air.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/scenario/parse.hpp"

namespace flapsim::cases {
namespace {

scenario::Params defaults(const std::string& kind, const std::vector<std::string>& sets = {}) {
  const scenario::Kind* k = scenario::find_kind(kind);
  EXPECT_NE(k, nullptr) << kind;
  return scenario::default_scenario(*k, sets).params;
}

TEST(ParameterGroups, DefaultsBuildTheBuiltInIbisExactly) {
  for (const char* kind : {"ibis-fixed", "ibis-gait"}) {
    const bird::AnatomySpec a = anatomy_from(defaults(kind)), b = bird::AnatomySpec::ibis();
    EXPECT_EQ(a.body_mass, b.body_mass);
    EXPECT_EQ(a.body_frontal_area, b.body_frontal_area);
    EXPECT_EQ(a.body_drag_coefficient, b.body_drag_coefficient);
    EXPECT_EQ(a.shoulder_B, b.shoulder_B);
    for (int i = 0; i < bird::kFeathers; ++i) {
      EXPECT_EQ(a.feathers[i].rest_spread, b.feathers[i].rest_spread) << kind << " feather " << i;
      EXPECT_EQ(a.feathers[i].length, b.feathers[i].length);
    }
    const bird::GaitRelations r = relations_from(defaults(kind)), s{};
    EXPECT_EQ(r.q0_sX, s.q0_sX);
    EXPECT_EQ(r.q0_wY, s.q0_wY);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(r.phase[i], s.phase[i]) << kind << " phase " << i;
  }
  const coupling::CouplingOptions o = coupling_from(defaults("ibis-fixed"));
  EXPECT_EQ(o.rho, kAirDensity);
  EXPECT_EQ(o.nu, kAirViscosity);
  EXPECT_EQ(o.gait_blend_time, bird::kGaitBlendTime);
}

TEST(ParameterGroups, KeysReachTheModel) {
  const scenario::Params p =
      defaults("ibis-fixed", {"body.frontal_area=0.01", "body.cd=0.3",
                              "feathers.rest_spread="
                              "[-90, -60, -46, -26, -1, 6, 4]",
                              "body.free_pitch=true", "body.pitch=2", "gait.blend_time=0.5"});
  const coupling::CouplingOptions o = coupling_from(p);
  // The frontal area is the body ellipsoid's and its drag's (eq. 5): one key, both uses.
  EXPECT_EQ(o.bird.anatomy.body_frontal_area, 0.01);
  EXPECT_EQ(o.bird.anatomy.body_drag_coefficient, 0.3);
  EXPECT_DOUBLE_EQ(o.bird.anatomy.feathers[1].rest_spread, -60 * kDegToRad);
  EXPECT_EQ(o.bird.body_role[bird::kBodyPitch], multibody::Role::Free);
  EXPECT_DOUBLE_EQ(o.bird.body_lock[bird::kBodyPitch], 2 * kDegToRad);
  EXPECT_EQ(o.gait_blend_time, 0.5);
}

TEST(ParameterGroups, TheBirdInTheFlowNeedsItsFeathers) {
  try {
    coupling_from(defaults("ibis-fixed", {"feathers.enabled=false"}));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("feathers"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flapsim::cases
