// Scenario kind `ibis-fixed`: the Northern Bald Ibis flapping in the VPM flow with its body held
// fixed (paper sections 2.3, 4.2, 5.1; docs/coupling.md). The keys are the parameter groups of
// params.hpp; the run is coupling::run_coupled (coupling/run.hpp); as a validation case it
// checks validation/ibis_fixed_check.hpp (periodicity, lift peak phase, downstroke thrust, and
// the agreement with a run at h / refine_factor).
// Sign conventions: frame I, Z down: lift = -F_Z, thrust = +F_X. M_Y about the body's CoG (nose
// up positive).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <sys/resource.h>
#include <nlohmann/json.hpp>

#include "flapsim/cases/params.hpp"
#include "flapsim/coupling/run.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/validation/ibis_fixed_check.hpp"

namespace flapsim::cases {
namespace {

namespace cp = flapsim::coupling;
namespace val = flapsim::validation;
using scenario::Params;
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
  wake_keys(s);
  s.integer("time.periods", 5, {1, 1000}, "flapping periods N");
  output_keys(s, 4, 21, 8);
  checkpoint_key(s);
  s.boolean("validation.refined_run", true, "also run at h / refine_factor (resolution check)");
  s.real("validation.refine_factor", 1.5, {1.01, 4}, "", "h ratio of the refined run");
  s.real("tolerance.periodic", 0.02, Schema::positive(), "",
         "last two periods' mean forces differ by < this x |F|");
  s.real("tolerance.resolution", 0.05, Schema::positive(), "",
         "the two resolutions' last-period F_X, F_Z, M_Y each differ by < this x their value");
  s.real("tolerance.peak_phase", 0.125, Schema::positive(), "",
         "|t/T of max lift - mid-downstroke| < this");
}

cp::RunSpec spec_from(const Params& p) {
  cp::RunSpec s;
  s.model = coupling_from(p);
  s.resolution = resolution_from(p);
  s.domain = domain_from(p);
  s.periods = static_cast<int>(p.integer("time.periods"));
  s.diagnostics = diagnostics_from(p);
  s.output = output_from(p);
  s.output.checkpoint_every = static_cast<int>(p.integer("output.checkpoint_every"));
  s.label = "ibis-fixed h";
  return s;
}

nlohmann::json periods_json(const cp::RunResult& o) {
  nlohmann::json per = nlohmann::json::array();
  for (const auto& m : o.periods)
    per.push_back({{"FX_N", m.FX}, {"FZ_N", m.FZ}, {"MY_Nm", m.MY}, {"P_W", m.P}});
  return per;
}

/// The control-volume diagnostics of a run against its lifting-line forces (last period):
/// means, and the RMS over the period of the differences, relative to the RMS of the line force.
nlohmann::json cv_json(const cp::RunResult& o) {
  nlohmann::json j;
  const cp::ControlVolumeSummary& cv = o.cv;
  if (!o.has_cv || o.periods.empty() || cv.periods.size() < o.periods.size()) return j;
  auto box = [](const wake::Box& b) {
    return nlohmann::json{{"lo_m", {b.lo.x(), b.lo.y(), b.lo.z()}},
                          {"hi_m", {b.hi.x(), b.hi.y(), b.hi.z()}}};
  };
  const bool two = cv.boxes.size() > 1;
  j["box"] = box(cv.boxes[0]);
  if (two) j["box_long"] = box(cv.boxes[1]);
  j["sub_grid_nodes"] = cv.sub_grid_nodes;
  j["particles_outside_sub_grid"] = cv.particles_outside;
  j["cost_share_of_coupled_step"] = cv.seconds / std::max(1e-300, o.times.total());
  nlohmann::json per = nlohmann::json::array();
  for (const cp::CvPeriodMean& m : cv.periods)
    per.push_back({{"FX_cv_N", m.F.x()},
                   {"FZ_cv_N", m.F.z()},
                   {"FX_cv_long_N", m.F_long.x()},
                   {"FZ_cv_long_N", m.F_long.z()},
                   {"FX_profile_N", m.D_profile.x()},
                   {"FZ_profile_N", m.D_profile.z()},
                   {"steps", m.n}});
  j["period_means"] = per;
  const cp::PeriodMean& L = o.periods.back();
  const cp::CvPeriodMean& C = cv.periods[o.periods.size() - 1];
  j["FX_cv_mean_N"] = C.F.x();
  j["FZ_cv_mean_N"] = C.F.z();
  j["FX_line_mean_N"] = L.FX;
  j["FZ_line_mean_N"] = L.FZ;
  j["FX_profile_mean_N"] = C.D_profile.x();
  j["FZ_profile_mean_N"] = C.D_profile.z();
  j["FX_cv_minus_line_N"] = C.F.x() - L.FX;
  j["FZ_cv_minus_line_N"] = C.F.z() - L.FZ;
  // What the wake cannot show: the profile drag. F_cv ~ F_line - D_profile.
  j["FX_cv_minus_line_plus_profile_N"] = C.F.x() - L.FX + C.D_profile.x();
  j["FZ_cv_minus_line_plus_profile_N"] = C.F.z() - L.FZ + C.D_profile.z();
  if (two) {
    j["FX_cv_long_mean_N"] = C.F_long.x();
    j["FZ_cv_long_mean_N"] = C.F_long.z();
  }
  const cp::LastPeriod& l = o.last;
  const std::size_t n = std::min(l.FX.size(), l.FX_cv.size());
  double sx = 0, sz = 0, dx = 0, dz = 0, ex = 0, ez = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sx += l.FX[i] * l.FX[i], sz += l.FZ[i] * l.FZ[i];
    dx += std::pow(l.FX_cv[i] - l.FX[i], 2), dz += std::pow(l.FZ_cv[i] - l.FZ[i], 2);
    ex += std::pow(l.FX_cv[i] - l.FX[i] + l.DX_profile[i], 2);
    ez += std::pow(l.FZ_cv[i] - l.FZ[i] + l.DZ_profile[i], 2);
  }
  if (n > 0) {
    j["rms_rel_FX_cv_minus_line"] = std::sqrt(dx / sx);
    j["rms_rel_FZ_cv_minus_line"] = std::sqrt(dz / sz);
    j["rms_rel_FX_cv_minus_line_plus_profile"] = std::sqrt(ex / sx);
    j["rms_rel_FZ_cv_minus_line_plus_profile"] = std::sqrt(ez / sz);
  }
  return j;
}

/// The flow solver's split (vpm/times.hpp): {part: {"s": wall seconds, "calls": n}}.
nlohmann::json vpm_times_json(const vpm::VpmTimes& t) {
  nlohmann::json j = nlohmann::json::object();
  t.for_each([&](const char* name, const vpm::VpmTimes::Part& p) {
    j[name] = {{"s", p.s}, {"calls", p.calls}};
  });
  return j;
}

/// Wall times of a run (s): the coupling stages, the flow solver's parts, the diagnostics and
/// output around the steps; and the process's peak resident memory so far (getrusage
/// ru_maxrss: for the first run of the process, that run's peak).
nlohmann::json times_json(const cp::RunResult& o) {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double peak_rss = 1024.0 * double(ru.ru_maxrss);  // ru_maxrss is in KiB on Linux
  const cp::StageTimes& t = o.times;
  const double tot = t.total();
  const double per =
      o.periods.empty() ? 0.0 : o.wall_s / (double(o.steps) / double(o.steps_per_period));
  return {{"wall_s", o.wall_s},
          {"wall_per_period_s", per},
          {"share_flow_vpm_step", t.vpm_step / tot},
          {"share_flow_sample", t.flow_sample / tot},
          {"share_lifting_line_solve", t.circulation / tot},
          {"share_wing_geometry", t.geometry / tot},
          {"share_line_extraction", t.lines / tot},
          {"share_force_transfer_torques_power", t.feathers / tot},
          {"share_multibody", (t.multibody_step + t.gait_multibody + t.feathers) / tot},
          {"stage_s",
           {{"gait_multibody_state", t.gait_multibody},
            {"wing_geometry", t.geometry},
            {"lifting_line_extraction", t.lines},
            {"flow_sample", t.flow_sample},
            {"circulation_forces", t.circulation},
            {"feather_forces_torques_power", t.feathers},
            {"multibody_step", t.multibody_step},
            {"vpm_step", t.vpm_step}}},
          {"vpm_s", vpm_times_json(t.vpm)},
          {"frozen_wake_s", o.frozen_wake_s},
          {"output_s", o.output_s},
          {"control_volume_s", o.has_cv ? o.cv.seconds : 0.0},
          {"peak_rss_MiB", peak_rss / (1024.0 * 1024.0)},
          {"peak_rss_per_grid_node_B", peak_rss / double(std::max<std::size_t>(1, o.grid_nodes))}};
}

template <typename... A>
std::string fmt(const char* f, A... a) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

/// The console table: the period means of the last period against what they balance.
void table(const cp::RunResult& a, double weight, double q, scenario::Result& R) {
  const cp::PeriodMean& L = a.periods.back();
  R.add_row("lift -F_Z, last period", -L.FZ, "N", fmt("weight %.4g N", weight));
  R.add_row("thrust F_X, last period", L.FX, "N", fmt("body drag %.3g N (eq. 5)", a.body_drag));
  R.add_row("pitching moment M_Y", L.MY, "N m", "about the CoG, nose up > 0");
  R.add_row("mechanical power", L.P, "W", "both wings' joints");
  R.add_row("C_Z", L.FZ / (q * a.S), "", fmt("q S, S = %.4g m^2 (both wings)", a.S));
  R.add_row("C_X", L.FX / (q * a.S), "");
  R.add_row("C_M", L.MY / (q * a.S * a.cbar), "", fmt("q S c-bar, c-bar = %.4g m", a.cbar));
  if (a.has_cv && a.cv.periods.size() >= a.periods.size()) {
    const cp::CvPeriodMean& C = a.cv.periods[a.periods.size() - 1];
    R.add_row("control volume F_X (eq. 17)", C.F.x(), "N",
              fmt("lines' profile drag %.3g N has no wake signature", C.D_profile.x()));
    R.add_row("control volume F_Z (eq. 17)", C.F.z(), "N", fmt("lines %.4g N", L.FZ));
  }
  R.add_row("grid", std::to_string(a.grid_nodes) + " nodes",
            std::to_string(a.steps_per_period) + " steps per period");
  R.add_row("circulation solves",
            a.health.all_converged ? std::string("all converged")
                                   : std::to_string(a.health.unconverged_steps) + " unconverged");
}

const char* status_name(cp::Status s) {
  return s == cp::Status::ok ? "ok" : s == cp::Status::tumbled ? "tumbled" : "left_domain";
}

void run_ibis_fixed(const Params& p, scenario::RunContext& ctx) {
  const cp::RunSpec spec = spec_from(p);
  const cp::RunResult a = cp::run_coupled(spec, ctx.out, ctx.progress);
  require_held_bird_inside(a);
  const FlowParams flow = flow_from(p);
  const double q = 0.5 * flow.rho * flow.U0 * flow.U0;
  auto& H = ctx.result.headline;
  auto& M = ctx.result.metrics;
  const double weight = a.mass * p.real("gravity");  // body + wings (+ massless feathers)
  H["status"] = status_name(a.status);
  if (a.status != cp::Status::ok) H["status_detail"] = a.status_detail;
  H["S_both_wings_mid_downstroke_m2"] = a.S;
  H["cbar_m"] = a.cbar;
  H["steps_per_period"] = a.steps_per_period;
  H["grid_nodes"] = a.grid_nodes;
  M["period_means"] = periods_json(a);
  M["times"] = times_json(a);
  if (a.checkpoints > 0)
    M["checkpoint"] = {{"written", a.checkpoints},
                       {"bytes", a.checkpoint_bytes},
                       {"write_s_total", a.checkpoint_s}};
  const cp::SolverHealth& hl = a.health;
  M["all_newton_converged"] = hl.all_converged;
  M["newton_unconverged_steps"] = hl.unconverged_steps;
  M["newton_max_residual_rel"] = hl.max_residual;
  M["polar_extended_points"] = hl.polar_extended;
  M["polar_extended_fraction"] =
      double(hl.polar_extended) / std::max(1.0, double(hl.line_point_steps));
  H["polar"] = a.polar;
  M["vpm_cfl_violations"] = hl.cfl_violations;
  M["mb_substeps"] = a.mb_substeps;
  H["extraction_fallback_wing_steps"] = hl.extraction_fallbacks;
  M["extraction_attempts_per_wing_step"] =
      double(hl.extraction_attempts) / std::max(1L, 2 * a.steps);
  M["extraction_baseline_switches"] = hl.baseline_switches;
  if (a.has_cv) M["control_volume"] = cv_json(a);
  if (a.periods.empty()) {
    ctx.result.check("run completed", false,
                     a.status_detail.empty() ? "no whole period" : a.status_detail);
    return;
  }
  const cp::PeriodMean& L = a.periods.back();
  H["FX_mean_N"] = L.FX;
  H["FZ_mean_N"] = L.FZ;
  H["lift_mean_N"] = -L.FZ;
  H["weight_N"] = weight;
  H["MY_cog_mean_Nm"] = L.MY;
  H["body_drag_N"] = a.body_drag;
  H["thrust_minus_body_drag_N"] = L.FX - a.body_drag;
  H["CZ"] = L.FZ / (q * a.S);
  H["CX"] = L.FX / (q * a.S);
  H["CM"] = L.MY / (q * a.S * a.cbar);
  H["P_mean_W"] = L.P;
  if (a.has_cv && M["control_volume"].contains("FX_cv_mean_N")) {
    H["FX_cv_mean_N"] = M["control_volume"]["FX_cv_mean_N"];
    H["FZ_cv_mean_N"] = M["control_volume"]["FZ_cv_mean_N"];
    H["FX_profile_drag_mean_N"] = M["control_volume"]["FX_profile_mean_N"];
  }
  H["wall_per_period_s"] = M["times"]["wall_per_period_s"];
  // Acceptance (validation).
  const val::FlappingTolerances tol{p.real("tolerance.periodic"), p.real("tolerance.peak_phase"),
                                    p.real("tolerance.resolution")};
  const val::FlappingChecks c = val::check_flapping(a, tol);
  M["periodicity_rel"] = c.periodicity_rel;
  M["lift_peak_phase_t_over_T"] = c.lift_peak_phase;
  M["FX_mean_downstroke_N"] = c.FX_mean_downstroke;
  auto& R = ctx.result;
  R.check("run completed", c.completed, a.status_detail);
  R.check("periodicity", c.periodic,
          c.enough_periods ? fmt("%.2g of |F| between the last two periods (< %g)",
                                 c.periodicity_rel, tol.periodic)
                           : std::string("needs >= 5 periods"));
  R.check("lift peak at mid-downstroke", c.lift_peak,
          fmt("t/T = %+.3f (|.| < %g)", c.lift_peak_phase, tol.peak_phase));
  R.check("thrust in the downstroke", c.thrust,
          fmt("mean F_X %.3g N over the downstroke (> 0)", c.FX_mean_downstroke));
  table(a, weight, q, R);
  if (p.boolean("validation.refined_run") && a.status == cp::Status::ok) {
    const double f = p.real("validation.refine_factor");
    cp::RunSpec fine = spec;
    fine.resolution.h = spec.resolution.h / f;
    fine.output.series = "timeseries_refined";
    fine.output.full = false;  // no VTK, fields, snapshots (checkpoint_<series>.bin)
    fine.label = "ibis-fixed h/" + std::to_string(f);
    const cp::RunResult b = cp::run_coupled(fine, ctx.out, ctx.progress);
    M["refined"] = {{"h_m", fine.resolution.h}, {"times", times_json(b)}};
    if (!b.periods.empty()) {
      const cp::PeriodMean& B = b.periods.back();
      auto& F = M["refined"];
      F["period_means"] = periods_json(b);
      F["FX_mean_N"] = B.FX;
      F["FZ_mean_N"] = B.FZ;
      F["MY_mean_Nm"] = B.MY;
      F["P_mean_W"] = B.P;
      F["polar_extended_points"] = b.health.polar_extended;
      if (b.has_cv) F["control_volume"] = cv_json(b);
      F["newton_unconverged_steps"] = b.health.unconverged_steps;
      if (b.periods.size() >= 2)
        F["periodicity_rel"] = val::relative_difference(B, b.periods[b.periods.size() - 2]);
      const val::ResolutionChecks rc = val::check_resolution(a, b, tol);
      M["resolution_rel"] = rc.force;
      M["resolution_rel_FX"] = rc.FX;
      M["resolution_rel_FZ"] = rc.FZ;
      M["resolution_rel_MY"] = rc.MY;
      M["resolution_rel_P"] = rc.P;
      M["resolution_passed"] = rc.passed;
      R.check("resolution", rc.passed,
              fmt("h vs h/%g: F_X %.2g, F_Z %.2g, M_Y %.2g (each < %g)", f, rc.FX, rc.FZ, rc.MY,
                  tol.resolution));
      R.add_row("F_X at h/" + fmt("%g", f), B.FX, "N", fmt("%+.2g relative to h", rc.FX));
    } else {
      R.check("resolution", false, "the refined run completed no period");
    }
  }
  ctx.result.reference = {
      {"weight_N", weight},
      {"body_drag_N", "0.369 (eq. 5 at 15 m/s)"},
      {"periodicity_rel", "< tolerance.periodic: |F_last - F_previous| / |F_last| (X, Z)"},
      {"lift_peak_phase_t_over_T", "|.| < tolerance.peak_phase (0 = mid-downstroke)"},
      {"FX_mean_downstroke_N", "> 0 (thrust in the downstroke, section 5.1)"},
      {"resolution_rel_FX", "< tolerance.resolution, h vs h / refine_factor (also _FZ, _MY)"}};
}

}  // namespace

FLAPSIM_REGISTER_KIND(ibis_fixed, [] {
  scenario::Kind k;
  k.name = "ibis-fixed";
  k.summary = "Ibis flapping in the VPM flow, body held fixed: forces, moments, power, wake";
  k.validation = true;
  keys(k.schema);
  k.run = run_ibis_fixed;
  k.resumable = true;
  k.plan = [](const Params& p) { return coupled_plan(p, int(p.integer("time.periods"))); };
  k.plot_scripts = std::vector<std::string>({"plot_coupling.py", "render_wake.py"});
  return k;
}());

}  // namespace flapsim::cases
