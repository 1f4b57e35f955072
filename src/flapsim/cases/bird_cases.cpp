// Scenario kinds of the bird's body without air: the gait of the ibis with the body held fixed
// (`ibis-gait`, also the pigeon embodiment) and the validation cases `multibody-momentum` and
// `feathers-spread`. The keys are the parameter groups of params.hpp; the runs are
// coupling::run_gait (coupling/gait_run.hpp) and the checks of validation/bird_checks.hpp.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/bird/mjcf.hpp"
#include "flapsim/cases/params.hpp"
#include "flapsim/coupling/gait_run.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/validation/bird_checks.hpp"

namespace flapsim::cases {

namespace {

namespace fb = flapsim::bird;
using scenario::Params;
using scenario::Schema;

void run_ibis_gait(const Params& p, scenario::RunContext& ctx) {
  coupling::GaitRunSpec spec;
  spec.bird = bird_from(p, p.boolean("feathers.enabled"));
  spec.gait = gait_from(p);
  spec.relations = relations_from(p);
  spec.blend_time = p.real("gait.blend_time");
  spec.periods = static_cast<int>(p.integer("time.periods"));
  spec.steps_per_period = static_cast<int>(p.integer("time.steps_per_period"));
  spec.vtk_every = static_cast<int>(p.integer("output.vtk_every"));
  spec.snapshots = static_cast<int>(p.integer("output.snapshots"));
  const coupling::GaitRunResult r = coupling::run_gait(spec, ctx.out, ctx.progress);
  auto& h = ctx.result.headline;
  h["coordinates"] = r.coordinates;
  h["P_mean_last_period_W"] = r.P_mean_W;
  h["P_dissipated_by_feathers_W"] = r.P_dissipated_W;
  h["feather_settle_rate_rad_s"] = r.feather_settle_rate;
  for (int j = 0; j < fb::kWingJoints; ++j)
    h[std::string("tau_max_") + fb::wing_joint_name(j) + "_Nm"] = r.tau_max_Nm[j];
  // Energy balance over a period of a periodic motion: the mean joint power equals the power
  // the feather dampers dissipate (body fixed: T and all potentials return to their values).
  ctx.result.metrics["power_balance_W"] = r.P_mean_W - r.P_dissipated_W;
  auto& R = ctx.result;
  R.add_row("joint power, last period", r.P_mean_W, "W", "mean (eq. 7), both wings");
  R.add_row("dissipated by the feathers", r.P_dissipated_W, "W",
            "equals the joint power for a periodic motion");
  for (int j = 0; j < fb::kWingJoints; ++j)
    R.add_row(std::string("max |tau_") + fb::wing_joint_name(j) + "|", r.tau_max_Nm[j], "N m",
              j == 0 ? "right wing, last period" : "");
  R.add_row("coordinates", std::to_string(r.coordinates));
}

std::string export_gait_mjcf(const Params& p) {
  fb::MjcfOptions o;
  o.model_name = p.string("title").empty() ? "flapsim_bird" : p.string("title");
  return fb::to_mjcf(fb::build_bird(bird_from(p, false)), o);
}

}  // namespace

FLAPSIM_REGISTER_KIND(ibis_gait, [] {
  scenario::Kind k;
  k.name = "ibis-gait";
  k.summary = "Bird's gait with the body held fixed, no air: trajectories, torques, power";
  anatomy_keys(k.schema);
  body_keys(k.schema);
  gait_keys(k.schema);
  gravity_key(k.schema, 0.0);
  k.schema.integer("time.periods", 2, {1, 1000}, "flapping periods (the last one is reported)");
  k.schema.integer("time.steps_per_period", 400, {20, 1000000}, "RK4 steps per period");
  output_keys(k.schema, 10, -1, 8);
  k.run = run_ibis_gait;
  k.plot_scripts = {"plot_bird.py"};
  k.export_mjcf = export_gait_mjcf;
  return k;
}());

FLAPSIM_REGISTER_KIND(multibody_momentum, [] {
  scenario::Kind k;
  k.name = "multibody-momentum";
  k.summary = "Free-floating bird, no gravity: linear and angular momentum conserved (1e-9)";
  k.validation = true;
  anatomy_keys(k.schema);
  gait_keys(k.schema);
  k.schema.integer("time.periods", 2, {1, 100}, "flapping periods");
  k.schema.integer("time.steps_per_period", 2000, {20, 1000000}, "RK4 steps per period");
  k.schema.real("check.tolerance", validation::kMomentumTolerance, Schema::positive(), "",
                "max relative drift of linear and angular momentum");
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    const int spp = static_cast<int>(p.integer("time.steps_per_period"));
    const validation::MomentumReport r = validation::momentum_check(
        anatomy_from(p), gait_from(p), p.boolean("feathers.enabled"),
        static_cast<int>(p.integer("time.periods")), ctx.quick ? spp / 2 : spp);
    const double tol = p.real("check.tolerance");
    auto& mt = ctx.result.metrics;
    mt["linear_momentum_drift_rel"] = r.rel_linear();
    mt["angular_momentum_drift_rel"] = r.rel_angular();
    mt["linear_momentum_drift_kg_m_s"] = r.max_linear;
    mt["angular_momentum_drift_kg_m2_s"] = r.max_angular;
    mt["linear_momentum_scale_kg_m_s"] = r.linear_scale;
    mt["angular_momentum_scale_kg_m2_s"] = r.angular_scale;
    mt["com_drift_m"] = r.com_drift;
    mt["body_travel_m"] = r.body_travel;
    mt["coordinates"] = r.nq;
    mt["steps"] = r.steps;
    ctx.result.reference["momentum"] = "exactly conserved (zero initial momentum, no gravity)";
    ctx.result.reference["tolerance_rel"] = tol;
    ctx.result.passed = validation::passed(r, tol);
  };
  return k;
}());

FLAPSIM_REGISTER_KIND(feathers_spread, [] {
  scenario::Kind k;
  k.name = "feathers-spread";
  k.summary = "Feathers keep their order along the trailing edge, p3 aligned with the hand";
  k.validation = true;
  anatomy_keys(k.schema);
  gait_keys(k.schema);
  k.schema.integer("time.periods", 2, {1, 100}, "flapping periods (the last one is checked)");
  k.schema.integer("time.steps_per_period", 1000, {20, 1000000}, "RK4 steps per period");
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    const validation::SpreadReport r = validation::feather_spread_check(
        anatomy_from(p), gait_from(p), static_cast<int>(p.integer("time.periods")),
        static_cast<int>(p.integer("time.steps_per_period")));
    auto& mt = ctx.result.metrics;
    for (int k2 = 0; k2 + 1 < fb::kFeathers; ++k2) {
      const std::string pair = std::string(fb::feather_name(k2)) + "-" + fb::feather_name(k2 + 1);
      mt["tip_order_min_m"][pair] = r.min_tip_order[k2];
      mt["fan_angle_min_deg"][pair] = r.min_angle[k2] * kRadToDeg;
      mt["fan_angle_max_deg"][pair] = r.max_angle[k2] * kRadToDeg;
    }
    mt["shaft_distance_min_m"] = r.min_shaft_distance;
    mt["p3_misalignment_max_rad"] = r.max_p3_misalignment;
    mt["camber_max_deg"] = r.max_camber * kRadToDeg;
    mt["spread_change_max_deg"] = r.max_spread_change * kRadToDeg;
    ctx.result.reference["tip_order_min_m"] = "> 0 for every pair (tips in root order)";
    ctx.result.reference["shaft_distance_min_m"] = "> 0 (neighbouring shafts never cross)";
    ctx.result.reference["p3_misalignment_max_rad"] = "< 1e-12 (rigid on the hand)";
    ctx.result.passed = validation::passed(r);
  };
  return k;
}());

}  // namespace flapsim::cases
