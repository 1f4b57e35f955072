// Scenario kinds of the bird's body (issue 3): the gait of the ibis with the body held fixed
// (`ibis-gait`, also used for the pigeon embodiment) and the validation cases
// `multibody-momentum` and `feathers-spread`. This file translates scenario Params (TOML units:
// degrees, metres) into the bird module's plain spec structs (SI, radians) and runs the bird
// library code (validation/bird_checks.hpp for the validation cases).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/bird/bird.hpp"
#include "flapsim/bird/mjcf.hpp"
#include "flapsim/bird/power.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/multibody/dynamics.hpp"
#include "flapsim/multibody/energy.hpp"
#include "flapsim/multibody/kinematics.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/validation/bird_checks.hpp"

namespace flapsim::cases {

namespace {

namespace fb = flapsim::bird;
namespace mb = flapsim::multibody;
using scenario::Params;
using scenario::Schema;

std::vector<double> deg(const std::vector<double>& rad) {
  std::vector<double> d;
  for (double r : rad) d.push_back(r * kRadToDeg);
  return d;
}

// ---- anatomy keys (defaults: AnatomySpec::ibis(), appendix A) --------------------------------
void anatomy_keys(Schema& s) {
  const fb::AnatomySpec a = fb::AnatomySpec::ibis();
  s.real("body.mass", a.body_mass, Schema::positive(), "kg", "body mass (section 3)");
  s.real("body.frontal_area", a.body_frontal_area, Schema::positive(), "m2",
         "frontal area S_b of the body ellipsoid (section 3)");
  s.real("body.density", a.body_density, Schema::positive(), "kg/m3",
         "body density: sets the ellipsoid's semi-axis along X (docs/bird.md)");
  s.reals("body.shoulder",
          std::vector<double>{a.shoulder_B.x(), a.shoulder_B.y(), a.shoulder_B.z()}, 3, {}, "m",
          "right shoulder in body axes (left: y negated)");
  s.real("wing.mass", a.wing_mass, Schema::positive(), "kg", "mass of one wing's bones");
  s.real("wing.l_arm", a.l_arm, Schema::positive(), "m", "arm (humerus) length l_a");
  s.real("wing.l_forearm", a.l_forearm, Schema::positive(), "m", "forearm length l_f");
  s.real("wing.l_hand", a.l_hand, Schema::positive(), "m", "hand length l_h");
  s.real("wing.bone_radius", a.bone_radius, Schema::positive(), "m",
         "radius of the bones' mass cylinders");
  std::vector<double> len, pos, spread;
  std::vector<std::int64_t> bone;
  for (const auto& f : a.feathers) {
    len.push_back(f.length);
    pos.push_back(f.position);
    spread.push_back(std::round(f.rest_spread * kRadToDeg * 1e9) / 1e9);  // exact degrees
    bone.push_back(static_cast<std::int64_t>(f.bone));
  }
  s.boolean("feathers.enabled", true, "model the 7 control-feathers per wing");
  s.reals("feathers.length", len, fb::kFeathers, Schema::positive(), "m",
          "lengths p3, p2, p1, s1, s2, s3, s4 (table 4)");
  s.integers("feathers.bone", bone, fb::kFeathers, {0, 2},
             "bone of each feather: 0 arm, 1 forearm, 2 hand");
  s.reals("feathers.position", pos, fb::kFeathers, {0, 1}, "",
          "attachment point as a fraction of the bone from its root");
  s.reals("feathers.rest_spread", spread, fb::kFeathers, {-180, 180}, "deg",
          "rest orientation about the bone's Z from backward (p3 must be -90)");
  s.real("feathers.K_camber", a.K_camber, Schema::nonneg(), "N*m/rad", "camber spring K_X");
  s.real("feathers.C_camber", a.C_camber, Schema::positive(), "N*m*s/rad", "camber damper C_X");
  s.real("feathers.C_spread", a.C_spread, Schema::positive(), "N*m*s/rad", "spreading damper C_Y");
  s.real("feathers.s1_rest_twist_gain", a.s1_rest_twist_gain, {}, "",
         "s1 camber rest angle / q_wY (appendix A: 0.5)");
  s.reals("tendons.K", std::vector<double>(a.K_tendon.begin(), a.K_tendon.end()), fb::kFeathers - 1,
          Schema::nonneg(), "N/m", "stiffness p3-p2, p2-p1, p1-s1, s1-s2, s2-s3, s3-s4 (table 5)");
  s.real("tendons.K_s4s4", a.K_s4s4, Schema::nonneg(), "N/m", "s4-s4 tendon stiffness");
  s.real("tendons.L0_s4s4", a.L0_s4s4, Schema::nonneg(), "m", "s4-s4 tendon rest length");
}

fb::AnatomySpec anatomy_from(const Params& p) {
  fb::AnatomySpec a = fb::AnatomySpec::ibis();
  a.body_mass = p.real("body.mass");
  a.body_frontal_area = p.real("body.frontal_area");
  a.body_density = p.real("body.density");
  const auto& sh = p.reals("body.shoulder");
  a.shoulder_B = Vec3(sh[0], sh[1], sh[2]);
  a.wing_mass = p.real("wing.mass");
  a.l_arm = p.real("wing.l_arm");
  a.l_forearm = p.real("wing.l_forearm");
  a.l_hand = p.real("wing.l_hand");
  a.bone_radius = p.real("wing.bone_radius");
  for (int i = 0; i < fb::kFeathers; ++i) {
    a.feathers[i].length = p.reals("feathers.length")[i];
    a.feathers[i].bone = static_cast<fb::Bone>(p.integers("feathers.bone")[i]);
    a.feathers[i].position = p.reals("feathers.position")[i];
    a.feathers[i].rest_spread = p.reals("feathers.rest_spread")[i] * kDegToRad;
  }
  a.K_camber = p.real("feathers.K_camber");
  a.C_camber = p.real("feathers.C_camber");
  a.C_spread = p.real("feathers.C_spread");
  a.s1_rest_twist_gain = p.real("feathers.s1_rest_twist_gain");
  for (int i = 0; i + 1 < fb::kFeathers; ++i) a.K_tendon[i] = p.reals("tendons.K")[i];
  a.K_s4s4 = p.real("tendons.K_s4s4");
  a.L0_s4s4 = p.real("tendons.L0_s4s4");
  try {
    fb::validate(a);
  } catch (const InputError& e) {
    throw InputError(p.file().empty() ? "scenario" : p.file(), e.problem());
  }
  return a;
}

// ---- gait keys (figure 6's values by default) -------------------------------------------------
void gait_keys(Schema& s) {
  const fb::GaitRelations r;
  s.real("gait.q0_sY", 5.0, {-90, 90}, "deg", "mean shoulder pitch q0_sY (independent)");
  s.real("gait.A_sY", 2.0, {-90, 90}, "deg", "shoulder pitch amplitude A_sY (independent)");
  s.real("gait.A_sX", 60.0, {0, 89}, "deg", "flapping amplitude A_sX (independent)");
  s.real("gait.q0_sZ", 30.0, {-90, 90}, "deg", "mean shoulder sweep q0_sZ (independent)");
  s.real("gait.f", 4.0, Schema::positive(), "Hz", "flapping frequency (section 3)");
  s.real("gait.blend_time", 0.25, Schema::positive(), "s",
         "duration of a smooth transition when gait parameters change");
  s.real("gait.relations.q0_sX", r.q0_sX * kRadToDeg, {-90, 90}, "deg", "q0_sX (section 4.1)");
  s.real("gait.relations.A_sZ_per_A_sX", r.A_sZ_per_A_sX, {}, "", "A_sZ / A_sX");
  s.real("gait.relations.q0_eZ_per_A_sX", r.q0_eZ_per_A_sX, {}, "", "q0_eZ / A_sX");
  s.real("gait.relations.A_eZ_per_A_sX", r.A_eZ_per_A_sX, {}, "", "A_eZ / A_sX");
  s.real("gait.relations.q0_wY", r.q0_wY * kRadToDeg, {-90, 90}, "deg", "q0_wY");
  s.real("gait.relations.A_wY_per_A_sX", r.A_wY_per_A_sX, {}, "", "A_wY / A_sX");
  s.reals("gait.relations.phase", deg(std::vector<double>(r.phase.begin(), r.phase.end())), 5,
          {-360, 360}, "deg", "phases of sY, sX, sZ, eZ, wY (wZ = -eZ)");
}

fb::GaitParams gait_from(const Params& p) {
  return {p.real("gait.q0_sY") * kDegToRad, p.real("gait.A_sY") * kDegToRad,
          p.real("gait.A_sX") * kDegToRad, p.real("gait.q0_sZ") * kDegToRad, p.real("gait.f")};
}

fb::GaitRelations relations_from(const Params& p) {
  fb::GaitRelations r;
  r.q0_sX = p.real("gait.relations.q0_sX") * kDegToRad;
  r.A_sZ_per_A_sX = p.real("gait.relations.A_sZ_per_A_sX");
  r.q0_eZ_per_A_sX = p.real("gait.relations.q0_eZ_per_A_sX");
  r.A_eZ_per_A_sX = p.real("gait.relations.A_eZ_per_A_sX");
  r.q0_wY = p.real("gait.relations.q0_wY") * kDegToRad;
  r.A_wY_per_A_sX = p.real("gait.relations.A_wY_per_A_sX");
  for (int i = 0; i < 5; ++i) r.phase[i] = p.reals("gait.relations.phase")[i] * kDegToRad;
  return r;
}

// ---- ibis-gait: body fixed, no air ---------------------------------------------------------
io::PolyData skeleton_poly(const fb::Bird& b, const mb::Data& d) {
  io::PolyData poly;
  auto add = [&](const Vec3& x) {
    poly.points.push_back({x.x(), x.y(), x.z()});
    return static_cast<std::int64_t>(poly.points.size() - 1);
  };
  const std::int64_t c = add(d.p_I[b.body]);
  for (int side = 0; side < 2; ++side) {
    poly.lines.push_back({c, add(fb::shoulder_position(b, d, side)),
                          add(fb::elbow_position(b, d, side)), add(fb::wrist_position(b, d, side)),
                          add(fb::hand_tip_position(b, d, side))});
  }
  return poly;
}

io::PolyData feathers_poly(const fb::Bird& b, const mb::Data& d) {
  io::PolyData poly;
  io::DataArray id{"feather", 1, {}};
  for (int side = 0; side < 2; ++side) {
    std::vector<std::int64_t> edge;
    for (int k = fb::kFeathers - 1; k >= 0; --k) {
      const Vec3 r = fb::feather_root(b, d, side, k), t = fb::feather_tip(b, d, side, k);
      const auto n = static_cast<std::int64_t>(poly.points.size());
      poly.points.push_back({r.x(), r.y(), r.z()});
      poly.points.push_back({t.x(), t.y(), t.z()});
      id.values.push_back(k);
      id.values.push_back(k);
      poly.lines.push_back({n, n + 1});
      edge.push_back(n + 1);
    }
    poly.lines.push_back(edge);  // trailing edge through the tips, root to tip
  }
  poly.point_data.push_back(id);
  return poly;
}

nlohmann::json point_json(const Vec3& x) { return {x.x(), x.y(), x.z()}; }

void run_gait(const Params& p, scenario::RunContext& ctx) {
  fb::BirdSpec spec;
  spec.anatomy = anatomy_from(p);
  spec.feathers = p.boolean("feathers.enabled");
  spec.gravity_I = Vec3(0, 0, p.real("gravity"));
  const auto& free = p.integers("body.free");
  const auto& pose = p.reals("body.pose");
  for (int k = 0; k < 6; ++k) {
    spec.body_role[k] = free[k] ? mb::Role::Free : mb::Role::Locked;
    spec.body_lock[k] = k < 3 ? pose[k] : pose[k] * kDegToRad;
  }
  const fb::Bird b = fb::build_bird(spec);
  const mb::Model& m = b.model;
  const fb::Gait gait(gait_from(p), relations_from(p), p.real("gait.blend_time"));
  const mb::PrescribedMotion motion = fb::gait_motion(b, gait, gait);
  const double T = 1.0 / p.real("gait.f");
  const int periods = static_cast<int>(p.integer("time.periods"));
  const int spp = static_cast<int>(p.integer("time.steps_per_period"));
  const int vtk_every = static_cast<int>(p.integer("output.vtk_every"));
  const int nsnap = static_cast<int>(p.integer("output.snapshots"));
  const double dt = T / spp;
  const long nsteps = static_cast<long>(periods) * spp;

  mb::State s(m);
  for (int k = 0; k < 6; ++k) s.q[b.body_coord[k]] = spec.body_lock[k];  // free ones start there
  VecX qdd = VecX::Zero(m.nq);
  motion(0.0, s.q, s.qd, qdd);
  const double settle = fb::settle_feathers(b, s);
  mb::Integrator integ(m);
  mb::Loads loads(m);
  mb::Data d(m);

  std::vector<std::string> cols{"t_s", "phase_deg"};
  for (int j = 0; j < fb::kWingJoints; ++j)
    cols.push_back(std::string("q_") + fb::wing_joint_name(j) + "_deg");
  for (int j = 0; j < fb::kWingJoints; ++j)
    cols.push_back(std::string("tau_") + fb::wing_joint_name(j) + "_Nm");
  for (const char* n : {"P_W", "P_right_W", "Pbar_W", "P_diss_W", "E_kin_J"}) cols.push_back(n);
  for (const char* pt : {"tip", "wrist"})
    for (const char* ax : {"x", "y", "z"}) cols.push_back(std::string(pt) + "_" + ax + "_m");
  for (const char* n : {"body_x_m", "body_z_m", "body_pitch_deg"}) cols.push_back(n);
  io::CsvWriter& csv = ctx.out.timeseries(cols);

  fb::PeriodAverage Pbar(T), Pdiss_bar(T);
  nlohmann::json snaps = nlohmann::json::array();
  const long snap_every = std::max<long>(1, spp / std::max(1, nsnap));
  double P_last_mean = 0, Pdiss_last_mean = 0;
  std::array<double, fb::kWingJoints> tau_max{};
  ctx.progress.start("ibis-gait", nsteps);
  for (long i = 0; i <= nsteps; ++i) {
    if (i > 0) integ.step_rk4(m, motion, loads, dt, s, d);
    integ.evaluate(m, motion, loads, s, d);  // exact torques and rates at the new state
    VecX rate = d.rate;
    const double P = fb::mechanical_power(b, s.q, s.qd, d.tau);
    const auto Pj = fb::joint_power(b, s.q, s.qd, d.tau);
    double P_right = 0;
    for (double x : Pj[0]) P_right += x;
    const double P_diss = fb::feather_dissipation(b, rate);
    mb::forward_kinematics(m, s.q, s.qd, d);
    const double Ek = mb::kinetic_energy(m, d);
    Pbar.add(s.t, P);
    Pdiss_bar.add(s.t, P_diss);
    const Vec3 sh = fb::shoulder_position(b, d, 0);
    const Vec3 tip = fb::wingtip_position(b, d, 0) - sh, wr = fb::wrist_position(b, d, 0) - sh;
    double phi, phid, phidd;
    gait.phase(s.t, phi, phid, phidd);
    std::vector<double> row{s.t, std::fmod(phi, 2 * kPi) * kRadToDeg};
    for (int j = 0; j < fb::kWingJoints; ++j) row.push_back(s.q[b.wing[0].coord[j]] * kRadToDeg);
    for (int j = 0; j < fb::kWingJoints; ++j) row.push_back(d.tau[b.wing[0].coord[j]]);
    row.insert(row.end(), {P, P_right, Pbar.full() ? Pbar.mean() : NAN, P_diss, Ek});
    row.insert(row.end(), {tip.x(), tip.y(), tip.z(), wr.x(), wr.y(), wr.z()});
    row.insert(row.end(), {s.q[b.body_coord[fb::kBodyX]], s.q[b.body_coord[fb::kBodyZ]],
                           s.q[b.body_coord[fb::kBodyPitch]] * kRadToDeg});
    csv.row(row);
    if (!std::isfinite(P)) throw RunError(i, "joint power", "non-finite joint torque");
    const bool last_period = i >= nsteps - spp;
    if (last_period)
      for (int j = 0; j < fb::kWingJoints; ++j)
        tau_max[j] = std::max(tau_max[j], std::abs(d.tau[b.wing[0].coord[j]]));
    if (i == nsteps) {
      P_last_mean = Pbar.mean();
      Pdiss_last_mean = Pdiss_bar.mean();
    }
    if (last_period && i < nsteps && (i - (nsteps - spp)) % snap_every == 0) {
      nlohmann::json sn;
      sn["t"] = s.t;
      sn["shoulder"] = point_json(sh);
      sn["bones"] = {
          point_json(fb::shoulder_position(b, d, 0)), point_json(fb::elbow_position(b, d, 0)),
          point_json(fb::wrist_position(b, d, 0)), point_json(fb::hand_tip_position(b, d, 0))};
      nlohmann::json fr = nlohmann::json::array(), ft = nlohmann::json::array();
      if (b.feathers)
        for (int k = 0; k < fb::kFeathers; ++k) {
          fr.push_back(point_json(fb::feather_root(b, d, 0, k)));
          ft.push_back(point_json(fb::feather_tip(b, d, 0, k)));
        }
      sn["feather_roots"] = fr;
      sn["feather_tips"] = ft;
      snaps.push_back(sn);
    }
    if (vtk_every > 0 && i % vtk_every == 0) {
      ctx.out.poly("skeleton", i, s.t, skeleton_poly(b, d));
      if (b.feathers) ctx.out.poly("feathers", i, s.t, feathers_poly(b, d));
    }
    ctx.progress.update(i, s.t);
  }
  ctx.progress.finish();
  {
    nlohmann::json j;
    j["frame"] = "inertial I (X forward, Y right wing, Z down), m; right wing";
    j["feather_names"] = {"p3", "p2", "p1", "s1", "s2", "s3", "s4"};
    j["snapshots"] = snaps;
    std::ofstream f(ctx.out.path("wing_snapshots.json"));
    f << j.dump(1);
    if (!f) throw RunError(-1, "I/O", "cannot write wing_snapshots.json");
  }
  auto& h = ctx.result.headline;
  h["coordinates"] = m.nq;
  h["P_mean_last_period_W"] = P_last_mean;
  h["P_dissipated_by_feathers_W"] = Pdiss_last_mean;
  h["feather_settle_rate_rad_s"] = settle;
  for (int j = 0; j < fb::kWingJoints; ++j)
    h[std::string("tau_max_") + fb::wing_joint_name(j) + "_Nm"] = tau_max[j];
  // Energy balance over a period of a periodic motion: the mean joint power equals the power
  // the feather dampers dissipate (body fixed: T and all potentials return to their values).
  ctx.result.metrics["power_balance_W"] = P_last_mean - Pdiss_last_mean;
}

std::string export_gait_mjcf(const Params& p) {
  fb::BirdSpec spec;
  spec.anatomy = anatomy_from(p);
  spec.feathers = false;
  spec.gravity_I = Vec3(0, 0, p.real("gravity"));
  fb::MjcfOptions o;
  o.model_name = p.string("title").empty() ? "flapsim_bird" : p.string("title");
  return fb::to_mjcf(fb::build_bird(spec), o);
}

}  // namespace

FLAPSIM_REGISTER_KIND(ibis_gait, [] {
  scenario::Kind k;
  k.name = "ibis-gait";
  k.summary = "Bird's gait with the body held fixed, no air: trajectories, torques, power";
  anatomy_keys(k.schema);
  gait_keys(k.schema);
  k.schema.real("gravity", 0.0, {}, "m/s2",
                "gravity along +Z (0: inertial torques and power only)");
  k.schema.integers("body.free", std::vector<std::int64_t>(6, 0), 6, {0, 1},
                    "per body coordinate x, y, z, yaw, pitch, roll: 1 free, 0 locked");
  k.schema.reals("body.pose", std::vector<double>(6, 0.0), 6, {}, "m, deg",
                 "body x, y, z (m) and yaw, pitch, roll (deg): lock or start values");
  k.schema.integer("time.periods", 2, {1, 1000}, "flapping periods (the last one is reported)");
  k.schema.integer("time.steps_per_period", 400, {20, 1000000}, "RK4 steps per period");
  k.schema.integer("output.vtk_every", 10, {0, 1000000}, "steps between VTK frames (0: none)");
  k.schema.integer("output.snapshots", 8, {1, 1000}, "wing snapshots over the last period");
  k.run = run_gait;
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
  k.schema.real("check.tolerance", 1e-9, Schema::positive(), "",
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
    // body_travel > 0: the body recoils, so conservation is not trivially satisfied.
    ctx.result.passed = r.rel_linear() < tol && r.rel_angular() < tol && r.body_travel > 1e-4;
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
    bool ordered = true;
    for (int k2 = 0; k2 + 1 < fb::kFeathers; ++k2) {
      const std::string pair = std::string(fb::feather_name(k2)) + "-" + fb::feather_name(k2 + 1);
      mt["tip_order_min_m"][pair] = r.min_tip_order[k2];
      mt["fan_angle_min_deg"][pair] = r.min_angle[k2] * kRadToDeg;
      mt["fan_angle_max_deg"][pair] = r.max_angle[k2] * kRadToDeg;
      ordered = ordered && r.min_tip_order[k2] > 0.0;
    }
    mt["shaft_distance_min_m"] = r.min_shaft_distance;
    mt["p3_misalignment_max_rad"] = r.max_p3_misalignment;
    mt["camber_max_deg"] = r.max_camber * kRadToDeg;
    mt["spread_change_max_deg"] = r.max_spread_change * kRadToDeg;
    ctx.result.reference["tip_order_min_m"] = "> 0 for every pair (tips in root order)";
    ctx.result.reference["shaft_distance_min_m"] = "> 0 (neighbouring shafts never cross)";
    ctx.result.reference["p3_misalignment_max_rad"] = "< 1e-12 (rigid on the hand)";
    ctx.result.passed = ordered && r.min_shaft_distance > 0.0 && r.max_p3_misalignment < 1e-12;
  };
  return k;
}());

}  // namespace flapsim::cases
