// Scenario kind `formation`: several ibises flapping in one resolved wake, bodies held fixed
// (coupling/formation.hpp; docs/formation.md). The keys are ibis-fixed's parameter groups
// (params.hpp) without the wake diagnostics, and the formation: an array of tables
// [[formation.bird]], one per bird, with its offset from the leader's place (dx behind, dy to
// the right, dz below, m) and the lag of its gait (phase, degrees of the period, or "spatial":
// 2 pi f dx / U0, the phase that puts its wingtip on the leader's wingtip path; "spatial-anti":
// that + 180 deg). Every bird flies the leader's gait. With formation.solo each bird also
// flies alone in the same domain, the reference of the differences reported and of the
// velocity the others induce at its lines.
// Sign conventions: frame I, Z down: lift = -F_Z, thrust = +F_X; M_Y about each bird's CoG.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/cases/params.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/coupling/run.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/vpm/memory.hpp"

namespace flapsim::cases {
namespace {

namespace cp = flapsim::coupling;
using scenario::Key;
using scenario::Params;
using scenario::Record;
using scenario::Schema;

void keys(Schema& s) {
  flow_keys(s);
  gravity_key(s, 9.81);
  anatomy_keys(s);
  body_keys(s);
  gait_keys(s);
  polar_keys(s);
  resolution_keys(s);
  domain_keys(s);
  s.integer("time.periods", 5, {1, 1000}, "flapping periods N");
  output_keys(s, 4, 21, 8);
  s.boolean("formation.solo", true,
            "also fly each bird alone in the same domain (the reference of the differences and "
            "of the velocity the others induce at its lines)");
  Schema bird;
  bird.string("name", std::string(), {},
              "name in the outputs (letters, digits, - and _; default bird1, bird2, ...)")
      .real("dx", 0.0, {-50, 50}, "m", "distance behind the leader's place (X_D = -dx)")
      .real("dy", 0.0, {-50, 50}, "m", "lateral offset, to the right (Y_D = dy)")
      .real("dz", 0.0, {-50, 50}, "m", "vertical offset, down (Z_D = dz)")
      .add_key(Key{"phase",
                   scenario::Type::Double,
                   0.0,
                   -3600,
                   3600,
                   false,
                   {"spatial", "spatial-anti"},
                   -1,
                   "deg",
                   "lag of its gait behind the leader's, degrees of the period; \"spatial\": "
                   "360 f dx / U0; \"spatial-anti\": that + 180",
                   {}});
  s.tables("formation.bird", bird, std::vector<Record>{Record{}},
           "one bird of the formation; the first is the leader (offset 0 by convention)");
}

/// The birds of the formation (offsets in D, phase lags in rad) from [[formation.bird]].
std::vector<cp::FormationBird> birds_from(const Params& p) {
  const FlowParams flow = flow_from(p);
  const double f = gait_from(p).f;
  const std::string where = p.where("formation.bird");
  std::vector<cp::FormationBird> out;
  const auto& tables = p.tables("formation.bird");
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const Record& r = tables[k];
    cp::FormationBird b;
    b.name = std::get<std::string>(r.at("name"));
    if (b.name.empty()) b.name = "bird" + std::to_string(k + 1);
    for (char c : b.name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
        throw InputError(where, "formation.bird[" + std::to_string(k + 1) + "].name '" + b.name +
                                    "': letters, digits, - and _ only (it names files)");
    const double dx = std::get<double>(r.at("dx"));
    b.offset_D = Vec3(-dx, std::get<double>(r.at("dy")), std::get<double>(r.at("dz")));
    const auto& ph = r.at("phase");
    if (const double* deg = std::get_if<double>(&ph))
      b.phase = *deg * kDegToRad;
    else
      b.phase = cp::spatial_phase(dx, f, flow.U0) +
                (std::get<std::string>(ph) == "spatial-anti" ? kPi : 0.0);
    out.push_back(b);
  }
  return out;
}

cp::RunSpec spec_from(const Params& p) {
  cp::RunSpec s;
  s.model = coupling_from(p);
  for (int i = 0; i < 6; ++i) {
    const std::string key = std::string("body.free_") + bird::body_coord_name(i);
    if (p.boolean(key))
      throw InputError(p.where(key), "key '" + key + "': the birds of a formation are held fixed");
  }
  s.resolution = resolution_from(p);
  s.domain = domain_from(p);
  s.periods = static_cast<int>(p.integer("time.periods"));
  s.output = output_from(p);
  s.birds = birds_from(p);
  s.label = "formation";
  return s;
}

template <typename... A>
std::string fmt(const char* f, A... a) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

nlohmann::json mean_json(const cp::BirdPeriodMean& m) {
  return {{"FX_N", m.FX}, {"FZ_N", m.FZ}, {"lift_N", -m.FZ}, {"MY_Nm", m.MY}, {"P_W", m.P}};
}

/// upwash_<name>.csv: along the span (left tip -> root, right root -> tip: Y increasing), the
/// last period's mean line-point position and sampled velocity in formation and alone, their
/// difference (what the others induce, with the change of the bird's own wake they cause) and
/// the part from the others' bound vorticity (frame D, Z down: upwash = -u_Z).
void write_upwash(io::Output& out, const cp::FormationRecord& f, const cp::FormationRecord* solo) {
  io::CsvWriter& csv = out.timeseries(
      {"side", "point", "x_m", "y_m", "z_m", "uX_m_s", "uY_m_s", "uZ_m_s", "uX_solo_m_s",
       "uY_solo_m_s", "uZ_solo_m_s", "duX_others_m_s", "duY_others_m_s", "duZ_others_m_s",
       "upwash_others_m_s", "uX_bound_others_m_s", "uY_bound_others_m_s", "uZ_bound_others_m_s"},
      "upwash_" + f.bird.name);
  const double nan = std::nan("");
  for (int side : {1, 0}) {  // solver order: right root -> tip, left tip -> root
    if (side >= int(f.x.size())) continue;
    for (std::size_t k = 0; k < f.x[side].size(); ++k) {
      const Vec3& x = f.x[side][k];
      const Vec3& u = f.u[side][k];
      const Vec3& ub = f.u_other_bound[side][k];
      Vec3 us = Vec3::Constant(nan);
      if (solo && side < int(solo->u.size()) && k < solo->u[side].size() && solo->samples[side] > 0)
        us = solo->u[side][k];
      const Vec3 du = u - us;
      csv.row({double(side), double(k), x.x(), x.y(), x.z(), u.x(), u.y(), u.z(), us.x(), us.y(),
               us.z(), du.x(), du.y(), du.z(), -du.z(), ub.x(), ub.y(), ub.z()});
    }
  }
}

const char* status_name(cp::Status s) {
  return s == cp::Status::ok ? "ok" : s == cp::Status::tumbled ? "tumbled" : "left_domain";
}

void run_formation(const Params& p, scenario::RunContext& ctx) {
  const cp::RunSpec spec = spec_from(p);
  const cp::RunResult a = cp::run_coupled(spec, ctx.out, ctx.progress);
  require_held_bird_inside(a);
  const std::size_t n = spec.birds.size();
  // Each bird alone, in the same domain (a single bird is its own reference).
  std::vector<cp::RunResult> solo;
  if (p.boolean("formation.solo") && n > 1 && a.status == cp::Status::ok)
    for (std::size_t k = 0; k < n; ++k) {
      cp::RunSpec s = spec;
      s.alone = int(k);
      s.output.full = false;
      s.output.series = "solo_" + spec.birds[k].name;
      s.label = "formation: " + spec.birds[k].name + " alone";
      solo.push_back(cp::run_coupled(s, ctx.out, ctx.progress));
    }
  auto& H = ctx.result.headline;
  auto& M = ctx.result.metrics;
  auto& R = ctx.result;
  H["status"] = status_name(a.status);
  if (a.status != cp::Status::ok) H["status_detail"] = a.status_detail;
  H["birds"] = n;
  H["grid_nodes"] = a.grid_nodes;
  H["steps_per_period"] = a.steps_per_period;
  H["wall_s"] = a.wall_s;
  H["polar"] = a.polar;
  M["vpm_cfl_violations"] = a.health.cfl_violations;
  const double nan = std::nan("");
  io::CsvWriter& csv =
      ctx.out.timeseries({"bird", "dx_m", "dy_m", "dz_m", "phase_deg", "FX_N", "FZ_N", "MY_Nm",
                          "P_W", "FX_solo_N", "FZ_solo_N", "MY_solo_Nm", "P_solo_W"},
                         "formation");
  nlohmann::json birds = nlohmann::json::array();
  bool all_periods = true;
  for (std::size_t k = 0; k < a.birds.size(); ++k) {
    const cp::FormationRecord& f = a.birds[k];
    const cp::FormationBird& b = f.bird;
    nlohmann::json j{{"name", b.name},
                     {"dx_m", -b.offset_D.x()},
                     {"dy_m", b.offset_D.y()},
                     {"dz_m", b.offset_D.z()},
                     {"phase_deg", b.phase * kRadToDeg},
                     {"newton_unconverged_steps", f.unconverged_steps},
                     {"polar_extended_points", f.polar_extended},
                     {"extraction_fallback_wing_steps", f.extraction_fallbacks}};
    nlohmann::json per = nlohmann::json::array();
    for (const cp::BirdPeriodMean& m : f.periods) per.push_back(mean_json(m));
    j["period_means"] = per;
    cp::BirdPeriodMean L{nan, nan, nan, nan}, S{nan, nan, nan, nan};
    if (!f.periods.empty()) L = f.periods.back(), j["last_period"] = mean_json(L);
    all_periods = all_periods && !f.periods.empty();
    const cp::FormationRecord* fs = nullptr;
    if (k < solo.size() && !solo[k].birds.empty() && !solo[k].birds[0].periods.empty()) {
      fs = &solo[k].birds[0];
      S = fs->periods.back();
      j["solo_last_period"] = mean_json(S);
      j["minus_solo"] = {{"FX_N", L.FX - S.FX},   {"FZ_N", L.FZ - S.FZ},
                         {"lift_N", S.FZ - L.FZ}, {"MY_Nm", L.MY - S.MY},
                         {"P_W", L.P - S.P},      {"P_rel", (L.P - S.P) / S.P}};
    }
    csv.row({double(k + 1), -b.offset_D.x(), b.offset_D.y(), b.offset_D.z(), b.phase * kRadToDeg,
             L.FX, L.FZ, L.MY, L.P, S.FX, S.FZ, S.MY, S.P});
    write_upwash(ctx.out, f, fs);
    birds.push_back(j);
    R.add_row(
        b.name + ": lift -F_Z", -L.FZ, "N",
        fs ? fmt("alone %.4g N", -S.FZ) : fmt("dx %g, dy %g m", -b.offset_D.x(), b.offset_D.y()));
    R.add_row(b.name + ": thrust F_X", L.FX, "N", fs ? fmt("alone %.4g N", S.FX) : "");
    R.add_row(b.name + ": power", L.P, "W", fs ? fmt("alone %.4g W", S.P) : "both wings' joints");
  }
  H["formation"] = birds;
  nlohmann::json st = nlohmann::json::array();
  for (const cp::RunResult& s : solo) st.push_back({{"wall_s", s.wall_s}});
  M["solo_runs"] = st;
  R.add_row("grid", std::to_string(a.grid_nodes) + " nodes",
            std::to_string(a.steps_per_period) + " steps per period");
  R.check("run completed", a.status == cp::Status::ok && all_periods,
          a.status_detail.empty() ? "" : a.status_detail);
}

/// `flapsim check`: the grid holding every bird, the steps and the memory.
nlohmann::json plan(const Params& p) {
  const cp::RunSpec s = spec_from(p);
  std::vector<Vec3> x;
  for (const cp::FormationBird& b : s.birds) x.push_back(b.offset_D);
  const cp::CouplingOptions o = cp::apply(s.model, s.resolution, cp::holding_birds(s.domain, x));
  const vpm::MemoryEstimate e = vpm::estimate_memory(o.vpm);
  const long spp = std::lround(1.0 / (o.gait.f * o.dt));
  nlohmann::json j{{"grid", o.vpm.grid.n},    {"nodes", e.nodes},
                   {"h_m", o.vpm.grid.h},     {"dt_s", o.dt},
                   {"steps_per_period", spp}, {"steps", spp * s.periods},
                   {"birds", s.birds.size()}, {"memory_estimate_B", e.total()}};
  if (const auto m = vpm::available_memory_bytes()) j["memory_available_B"] = *m;
  return j;
}

}  // namespace

FLAPSIM_REGISTER_KIND(formation, [] {
  scenario::Kind k;
  k.name = "formation";
  k.summary = "Several ibises in one VPM wake, bodies fixed: per-bird forces, power, upwash";
  keys(k.schema);
  k.run = run_formation;
  k.plan = plan;
  return k;
}());

}  // namespace flapsim::cases
