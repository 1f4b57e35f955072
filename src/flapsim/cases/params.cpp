#include "flapsim/cases/params.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "flapsim/cases/common.hpp"
#include "flapsim/core/air.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/polar/tabulated.hpp"
#include "flapsim/vpm/memory.hpp"

namespace flapsim::cases {

namespace fb = flapsim::bird;
using scenario::Params;
using scenario::Schema;

namespace {

std::vector<double> deg(const std::vector<double>& rad) {
  std::vector<double> d;
  for (double r : rad) d.push_back(r * kRadToDeg);
  return d;
}

const char* const kBodyCoord[6] = {"x", "y", "z", "yaw", "pitch", "roll"};

}  // namespace

// ---- flow -------------------------------------------------------------------------------------
void flow_keys(Schema& s) {
  s.real("flow.speed", 15.0, Schema::positive(), "m/s", "flight speed U0 (section 3)");
  s.real("flow.density", kAirDensity, Schema::positive(), "kg/m3", "air density");
  s.real("flow.viscosity", kAirViscosity, Schema::positive(), "m2/s", "kinematic viscosity");
}

FlowParams flow_from(const Params& p) {
  return {p.real("flow.speed"), p.real("flow.density"), p.real("flow.viscosity")};
}

void gravity_key(Schema& s, double default_m_s2) {
  s.real("gravity", default_m_s2, {}, "m/s2",
         default_m_s2 == 0.0 ? "gravity along +Z (0: inertial torques and power only)"
                             : "gravity along +Z");
}

// ---- anatomy (defaults: AnatomySpec::ibis(), appendix A) --------------------------------------
void anatomy_keys(Schema& s) {
  const fb::AnatomySpec a = fb::AnatomySpec::ibis();
  s.real("body.mass", a.body_mass, Schema::positive(), "kg", "body mass (section 3)");
  s.real("body.frontal_area", a.body_frontal_area, Schema::positive(), "m2",
         "frontal area S_b of the body ellipsoid and of its drag (section 3, eq. 5)");
  s.real("body.cd", a.body_drag_coefficient, Schema::positive(), "",
         "body drag coefficient C_D,body (eq. 5)");
  s.real("body.length", a.body_length, Schema::positive(), "m",
         "length of the body ellipsoid along X (its pitch inertia; docs/bird.md)");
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
  a.body_drag_coefficient = p.real("body.cd");
  a.body_length = p.real("body.length");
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
    // The key holds whole degrees for the defaults: keep the built-in radians when it does,
    // so that a default scenario builds exactly the built-in bird.
    const double d = p.reals("feathers.rest_spread")[i];
    const double built_in = a.feathers[i].rest_spread;
    if (d != std::round(built_in * kRadToDeg * 1e9) / 1e9)
      a.feathers[i].rest_spread = d * kDegToRad;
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

// ---- body coordinates -------------------------------------------------------------------------
void body_keys(Schema& s) {
  for (int k = 0; k < 6; ++k)
    s.boolean(std::string("body.free_") + kBodyCoord[k], false,
              std::string("free the body coordinate ") + kBodyCoord[k] + " (default locked)");
  // The body's X defaults to minus the default shoulder X: the wings then sit where the
  // domain's defaults (coupling::Domain, the wake boxes) expect them, X -0.33..0 m.
  const double x0 = -fb::AnatomySpec::ibis().shoulder_B.x();
  for (int k = 0; k < 6; ++k)
    s.real(std::string("body.") + kBodyCoord[k], k == 0 ? x0 : 0.0, {}, k < 3 ? "m" : "deg",
           std::string("body ") + kBodyCoord[k] + (k < 3 ? " in the domain frame" : " angle") +
               ": lock value, or start value if free" +
               (k == 0 ? " (default: minus the default shoulder X, the shoulders at X = 0)" : ""));
}

fb::BirdSpec bird_from(const Params& p, bool feathers) {
  fb::BirdSpec spec;
  spec.anatomy = anatomy_from(p);
  spec.feathers = feathers;
  spec.gravity_I = Vec3(0, 0, p.real("gravity"));
  for (int k = 0; k < 6; ++k) {
    const std::string c = kBodyCoord[k];
    spec.body_role[k] =
        p.boolean("body.free_" + c) ? multibody::Role::Free : multibody::Role::Locked;
    spec.body_lock[k] = p.real("body." + c) * (k < 3 ? 1.0 : kDegToRad);
  }
  return spec;
}

// ---- gait (figure 6's values by default) ------------------------------------------------------
void gait_keys(Schema& s, const std::array<double, 4>& d) {
  const fb::GaitRelations r;
  s.real("gait.q0_sY", d[0], {-90, 90}, "deg", "mean shoulder pitch q0_sY (independent)");
  s.real("gait.A_sY", d[1], {-90, 90}, "deg", "shoulder pitch amplitude A_sY (independent)");
  s.real("gait.A_sX", d[2], {0, 89}, "deg", "flapping amplitude A_sX (independent)");
  s.real("gait.q0_sZ", d[3], {-90, 90}, "deg", "mean shoulder sweep q0_sZ (independent)");
  s.real("gait.f", 4.0, Schema::positive(), "Hz", "flapping frequency (section 3)");
  s.real("gait.blend_time", fb::kGaitBlendTime, Schema::positive(), "s",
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
  // Angles kept as built in when the key holds the built-in value in degrees (see
  // anatomy_from): a default scenario runs exactly the built-in gait.
  const fb::GaitRelations def;
  auto angle = [&](const std::string& key, double built_in) {
    const double d = p.real(key);
    return d == built_in * kRadToDeg ? built_in : d * kDegToRad;
  };
  fb::GaitRelations r;
  r.q0_sX = angle("gait.relations.q0_sX", def.q0_sX);
  r.A_sZ_per_A_sX = p.real("gait.relations.A_sZ_per_A_sX");
  r.q0_eZ_per_A_sX = p.real("gait.relations.q0_eZ_per_A_sX");
  r.A_eZ_per_A_sX = p.real("gait.relations.A_eZ_per_A_sX");
  r.q0_wY = angle("gait.relations.q0_wY", def.q0_wY);
  r.A_wY_per_A_sX = p.real("gait.relations.A_wY_per_A_sX");
  for (int i = 0; i < 5; ++i) {
    const double d = p.reals("gait.relations.phase")[i];
    r.phase[i] = d == def.phase[i] * kRadToDeg ? def.phase[i] : d * kDegToRad;
  }
  return r;
}

// ---- polar ------------------------------------------------------------------------------------
void polar_keys(Schema& s) {
  s.string("polar.files",
           std::string("data/airfoils/as6092_Re100k_N9.pol,data/airfoils/as6092_Re140k_N9.pol,"
                       "data/airfoils/as6092_Re180k_N9.pol,data/airfoils/as6092_Re250k_N9.pol"),
           {}, "AS6092 XFOIL polars (comma-separated, relative to the repository)");
  s.string("polar.extension", std::string("flat-plate"), {},
           "beyond the tables' alpha range (-10..16 deg): flat-plate (blend to the flat plate) "
           "or hold-edge (edge coefficients held); polar/extension.hpp, docs/polar.md");
  s.string("polar.stall", std::string("separation-lag"), {"separation-lag", "quasi-steady"},
           "lift model past stall: separation-lag (the attachment lags its static value by "
           "tau = polar.lag_chords c/|V|; makes the line's solution unique, "
           "polar/separation.hpp) or quasi-steady (the static polar, the paper's model)");
  s.real("polar.lag_chords", 4.0, {0.01, 100}, "", "separation lag tau = this x c / |V_perp|");
  s.boolean("polar.section_moment", true,
            "the airfoil's pitching moment C_M about the quarter chord acts on the wing (false: "
            "forces only, as in the paper's force transfer, section 2.3)");
}

std::shared_ptr<const polar::Polar> polar_from(const Params& p, liftingline::LineParams& line) {
  std::vector<std::string> files;
  for (const auto& f : split_commas(p.string("polar.files"))) files.push_back(data_path(f));
  if (files.empty()) throw InputError(p.where("polar.files"), "no polar files listed");
  polar::FlatPlateExtension ext;
  ext.model = polar::parse_extension_model(p.string("polar.extension"), p.where("polar.extension"));
  auto polar = std::make_shared<polar::TabulatedPolar>(polar::load_tabulated_polar(files, ext));
  line.separation_lag.enabled = p.string("polar.stall") == "separation-lag";
  line.separation_lag.chords = p.real("polar.lag_chords");
  line.section_moment = p.boolean("polar.section_moment");
  if (line.separation_lag.enabled && ext.model != polar::ExtensionModel::kFlatPlate)
    throw InputError(p.where("polar.stall"),
                     "separation-lag needs polar.extension = flat-plate (its separated lift is the "
                     "flat plate's)");
  return polar;
}

// ---- resolution and domain --------------------------------------------------------------------
void resolution_keys(Schema& s) {
  const coupling::Resolution r;
  s.real("resolution.h", r.h, Schema::positive(), "m",
         "grid spacing h: the VPM grid, the lines' shedding spacing, their core and the flow's "
         "smoothing (core_over_h x h), the shed particles' volume h^3");
  s.real("resolution.cfl", r.cfl, {0.1, 8}, "", "U0 dt / h (dt rounded to divide the period)");
  s.integer("resolution.line_points", r.line_points, {5, 400}, "lifting-line points per wing");
  s.real("resolution.core_over_h", r.core_over_h, {0.5, 8}, "", "line Biot-Savart core / h");
  s.real("resolution.mb_dt_max", r.mb_dt_max, Schema::positive(), "s",
         "largest multibody RK4 substep");
  s.boolean("extraction.sticky_baseline", true,
            "start each step's line extraction with the previous step's tangent baseline "
            "(false: always 1 chord first); docs/coupling.md");
}

coupling::Resolution resolution_from(const Params& p) {
  coupling::Resolution r;
  r.h = p.real("resolution.h");
  r.cfl = p.real("resolution.cfl");
  r.line_points = static_cast<int>(p.integer("resolution.line_points"));
  r.core_over_h = p.real("resolution.core_over_h");
  r.mb_dt_max = p.real("resolution.mb_dt_max");
  return r;
}

void domain_keys(Schema& s) {
  const coupling::Domain d;
  s.real("domain.front", d.front, Schema::positive(), "m", "grid ahead of the body");
  s.real("domain.half_width", d.half_width, Schema::positive(), "m",
         "grid half width (Y); grown by whole cells if the control-volume box needs it");
  s.real("domain.half_height", d.half_height, Schema::positive(), "m",
         "grid half height (Z); grown by whole cells if the control-volume box needs it");
  s.real("domain.bird_behind", d.bird_behind, Schema::nonneg(), "m",
         "grid behind the body origin for the bird itself (its lines reach X = -0.33 m)");
  s.real("wake.periods", d.wake_periods, Schema::positive(), "",
         "wake kept behind the bird, periods");
  s.real("wake.outflow_length", d.outflow_length, Schema::positive(), "m",
         "outflow zone at the back");
}

coupling::Domain domain_from(const Params& p) {
  coupling::Domain d;
  d.front = p.real("domain.front");
  d.half_width = p.real("domain.half_width");
  d.half_height = p.real("domain.half_height");
  d.bird_behind = p.real("domain.bird_behind");
  d.wake_periods = p.real("wake.periods");
  d.outflow_length = p.real("wake.outflow_length");
  return d;
}

// ---- wake diagnostics -------------------------------------------------------------------------
// Default box: the line points of the default gait span X -0.33..0.00, |Y| <= 0.68, |Z| <= 0.51
// m (body at the origin); their P2M support adds 2h; the box adds >= 2 h beyond that at 5 cm.
void wake_keys(Schema& s) {
  s.boolean("wake.cv_box", true,
            "control-volume force of eq. 17 on a box around the bird every step (diagnostic)");
  s.real("wake.cv_x_back", -0.65, {}, "m", "control-volume box: back face (X)");
  s.real("wake.cv_x_front", 0.25, {}, "m", "control-volume box: front face (X)");
  s.real("wake.cv_half_width", 0.85, Schema::positive(), "m", "control-volume box: |Y| <= this");
  s.real("wake.cv_half_height", 0.7, Schema::positive(), "m", "control-volume box: |Z| <= this");
  s.string("wake.cv_vorticity", std::string("curl-u"), {"particles", "curl-u"},
           "omega in eq. 17: particles (the flow's nodal vorticity + the lines') or curl-u "
           "(curl of the total velocity, 4th-order differences)");
  s.real("wake.cv_x_back_long", -1.25, {}, "m",
         "a second, longer box (same but its back face here; = cv_x_back: none), to show that "
         "the force does not depend on where the box cuts the wake");
  s.boolean("wake.frozen", true,
            "frozen-wake picture (figure 12, wake/frozen_wake.hpp): at the end, the wake the "
            "frozen-wake assumption predicts next to the computed one (fields/wake_frozen, "
            "fields/wake_final, wake_top.csv, wake_side.csv, plots/coupling_frozen_wake.png)");
  s.real("wake.frozen_x", -0.65, {}, "m",
         "frozen wake: X of the near-wake slab (behind the wings' reach) whose snapshots are "
         "laid side by side");
}

coupling::DiagnosticsSpec diagnostics_from(const Params& p) {
  coupling::DiagnosticsSpec d;
  if (p.boolean("wake.cv_box")) {
    const double yb = p.real("wake.cv_half_width"), zb = p.real("wake.cv_half_height");
    const wake::Box box{Vec3(p.real("wake.cv_x_back"), -yb, -zb),
                        Vec3(p.real("wake.cv_x_front"), yb, zb)};
    d.cv_boxes.push_back(box);
    if (p.real("wake.cv_x_back_long") != box.lo.x()) {
      wake::Box longer = box;
      longer.lo.x() = p.real("wake.cv_x_back_long");
      d.cv_boxes.push_back(longer);
    }
  }
  d.cv_curl_u = p.string("wake.cv_vorticity") == "curl-u";
  d.cv_where = p.where("wake.cv_box");
  d.frozen_wake = p.boolean("wake.frozen");
  d.frozen_x = p.real("wake.frozen_x");
  return d;
}

// ---- output -----------------------------------------------------------------------------------
void output_keys(Schema& s, int vtk_every, int field_every, int snapshots) {
  s.integer("output.vtk_every", vtk_every, {0, 1000000},
            "steps between VTK frames of the bird (0: none)");
  if (field_every >= 0)
    s.integer("output.field_every", field_every, {0, 1000000}, "steps between wake .vti (0: none)");
  s.integer("output.snapshots", snapshots, {1, 1000}, "wing snapshots over the last period");
}

void checkpoint_key(Schema& s) {
  s.integer("output.checkpoint_every", 1, {0, 1000000},
            "periods between checkpoints (OUT/checkpoint.bin; power-table: one per flight and "
            "checkpoint_power_table.bin; also after the last period) that `flapsim run --resume "
            "OUT` continues from; 0: none");
}

coupling::OutputSpec output_from(const Params& p) {
  coupling::OutputSpec o;
  o.vtk_every = static_cast<int>(p.integer("output.vtk_every"));
  o.field_every = static_cast<int>(p.integer("output.field_every"));
  o.snapshots = static_cast<int>(p.integer("output.snapshots"));
  return o;
}

// ---- the coupled model ------------------------------------------------------------------------
coupling::CouplingOptions coupling_from(const Params& p) {
  if (!p.boolean("feathers.enabled"))
    throw InputError(p.where("feathers.enabled"),
                     "the bird in the flow needs its feathers (the lines' forces act on them)");
  coupling::CouplingOptions o;
  o.bird = bird_from(p, true);
  o.gait = gait_from(p);
  o.relations = relations_from(p);
  o.gait_blend_time = p.real("gait.blend_time");
  const FlowParams f = flow_from(p);
  o.U0 = f.U0;
  o.rho = f.rho;
  o.nu = f.nu;
  o.sticky_baseline = p.boolean("extraction.sticky_baseline");
  o.polar = polar_from(p, o.line);
  return o;
}

nlohmann::json coupled_plan(const scenario::Params& p, int periods) {
  const coupling::Resolution r = resolution_from(p);
  std::vector<wake::Box> boxes;  // the kinds without the wake diagnostics have no box
  if (p.values().count("wake.cv_box")) boxes = diagnostics_from(p).cv_boxes;
  const coupling::CouplingOptions o =
      coupling::apply(coupling_from(p), r, coupling::holding_boxes(domain_from(p), boxes, r.h));
  const bool checkpoints =
      p.values().count("output.checkpoint_every") && p.integer("output.checkpoint_every") > 0;
  const vpm::MemoryEstimate e = vpm::estimate_memory(o.vpm, checkpoints);
  const long spp = std::lround(1.0 / (o.gait.f * o.dt));
  nlohmann::json j{{"grid", o.vpm.grid.n},          {"nodes", e.nodes},
                   {"h_m", o.vpm.grid.h},           {"dt_s", o.dt},
                   {"steps_per_period", spp},       {"steps", spp * periods},
                   {"memory_estimate_B", e.total()}};
  if (checkpoints) j["memory_checkpoint_B"] = e.checkpoint_bytes;
  if (const auto a = vpm::available_memory_bytes()) j["memory_available_B"] = *a;
  return j;
}

void require_held_bird_inside(const coupling::RunResult& r) {
  if (r.status == coupling::Status::ok) return;
  throw InputError("domain.front, domain.half_width, domain.half_height",
                   r.status_detail +
                       ": the held bird's wing tips must stay 3 resolution.h inside the flow "
                       "grid; widen the domain on that side (domain.front ahead, "
                       "domain.half_width across, domain.half_height up and down) or refine "
                       "resolution.h");
}

}  // namespace flapsim::cases
