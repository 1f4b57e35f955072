// Validation cases of the immersed lifting line: `elliptic-wing`, `ll-remap`, `impulsive-start`
// (prescribed wake) and their `-vpm` variants (the wing in the VPM flow). Each kind reads its
// keys into a case of validation/wing_cases.hpp, runs it and writes its metrics; the wing's
// run, its wakes and the verdicts are in validation/wing_run.hpp, wing_wake.hpp and
// wing_cases.hpp.
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "flapsim/core/air.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/validation/wing_cases.hpp"

namespace flapsim::cases {
namespace {

using scenario::Params;
using scenario::Schema;
namespace v = flapsim::validation;

// ---- keys -------------------------------------------------------------------------------------
/// Keys of every wing case; the defaults (n, wake model, run length) differ per case.
void wing_keys(Schema& s, double ar, std::int64_t n, const std::string& wake = "prescribed",
               double spans = 5.0, double vpm_length = 3.0) {
  s.real("wing.aspect_ratio", ar, {1, 50}, "", "aspect ratio b^2/S of the elliptic wing");
  s.real("wing.span", 1.0, Schema::positive(), "m", "span b");
  s.real("wing.incidence", 5.0, {-15, 15}, "deg", "geometric incidence (thin-airfoil polar)");
  s.real("flow.speed", 10.0, Schema::positive(), "m/s", "free-stream speed U");
  s.real("flow.density", kAirDensity, Schema::positive(), "kg/m3", "air density");
  s.integer("resolution.n_per_span", n, {8, 1024}, "h = b / n; the line has n/2 cosine intervals");
  s.real("resolution.core_over_h", 2.0, {0.5, 8}, "", "Biot-Savart core / particle radius in h");
  s.real("resolution.cfl", 2.0, {0.25, 8}, "", "U dt / h");
  s.real("run.spans", spans, {0.1, 100}, "", "run length: wake length in spans");
  s.string("wake.model", wake, {"prescribed", "vpm"},
           "prescribed: free-stream-convected particles; vpm: the VPM flow solver");
  s.real("wake.vpm_length", vpm_length, {0.5, 50}, "",
         "VPM domain length behind the wing, spans (the last 0.5 b is the outflow zone)");
  s.string("wake.vpm_reprojection", std::string("closed"), {"closed", "particles", "off"},
           "VPM, every vpm_reproject_interval steps: closed = project wake + bound line (gradient "
           "method), "
           "particles = the solver's own (of the open particle field), off = none");
  s.integer("wake.vpm_reproject_interval", 20, {1, 1000},
            "VPM: steps between reprojections (paper: 20)");
  s.string("wake.vpm_shed", std::string("particles"), {"particles", "nodes"},
           "VPM: shed particles enter as they are (each given volume h^3 by the solver) or as "
           "nodal vorticity (one particle of volume h^3 per node)");
}

v::WingSpec wing_spec(const Params& prm) {
  v::WingSpec c;
  c.aspect_ratio = prm.real("wing.aspect_ratio");
  c.span_m = prm.real("wing.span");
  c.incidence_rad = prm.real("wing.incidence") * kDegToRad;
  c.speed_m_s = prm.real("flow.speed");
  c.density = prm.real("flow.density");
  c.n_per_span = static_cast<int>(prm.integer("resolution.n_per_span"));
  c.core_over_h = prm.real("resolution.core_over_h");
  c.cfl = prm.real("resolution.cfl");
  c.spans = prm.real("run.spans");
  c.wake.model = prm.string("wake.model") == "vpm" ? v::WakeModel::Vpm : v::WakeModel::Prescribed;
  c.wake.vpm_length_spans = prm.real("wake.vpm_length");
  const std::string& rp = prm.string("wake.vpm_reprojection");
  c.wake.vpm_reprojection = rp == "closed"      ? v::VpmReprojection::Closed
                            : rp == "particles" ? v::VpmReprojection::Particles
                                                : v::VpmReprojection::Off;
  c.wake.vpm_reproject_interval = static_cast<int>(prm.integer("wake.vpm_reproject_interval"));
  c.wake.vpm_shed =
      prm.string("wake.vpm_shed") == "nodes" ? v::VpmShed::Nodes : v::VpmShed::Particles;
  return c;
}

std::string number(double x) {  // shortest exact decimal form
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

nlohmann::json outcome_json(const v::WingOutcome& o) {
  nlohmann::json j = {{"CL", o.cl},
                      {"CL_over_prandtl", o.cl / o.cl_prandtl},
                      {"CDi", o.cdi},
                      {"CDi_over_prandtl", o.cdi / o.cdi_prandtl},
                      {"gamma_max_error_over_root", o.gamma_err},
                      {"closure_int_omega", o.closure.norm()},
                      {"closure_int_omega_xyz", {o.closure.x(), o.closure.y(), o.closure.z()}},
                      {"bound_int_omega", o.closure_scale},
                      {"max_newton_iterations", o.max_iterations},
                      {"all_converged", o.converged},
                      {"polar_extended", o.polar_extended},
                      {"steps", o.steps},
                      {"particles", o.particles},
                      {"wall_s", o.wall_s},
                      {"CDi_over_CL2_piAR", o.cdi / (o.cl * o.cl / (kPi * o.aspect_ratio))}};
  if (o.has_integrals) {
    j["CL_wake_impulse"] = o.cl_impulse;
    j["CL_line_over_wake_impulse"] = o.cl / o.cl_impulse;
  }
  return j;
}

const std::string kClosureReference = "<= " + number(v::kClosureTolerance) +
                                      " |bound| (prescribed wake): bound + shed integrate to zero";

// ---- elliptic-wing ----------------------------------------------------------------------------
/// The case from its keys. Two wings of equal aspect ratio or resolutions that do not increase
/// would be the same run twice: bad input, rejected before anything runs.
v::EllipticWingCase elliptic_case(const Params& prm, bool quick) {
  v::EllipticWingCase c;
  c.wing = wing_spec(prm);
  const double ar2 = prm.real("wing.second_aspect_ratio");
  if (ar2 == c.wing.aspect_ratio)
    throw InputError(prm.where("wing.second_aspect_ratio"),
                     "wing.second_aspect_ratio = " + number(ar2) +
                         " equals wing.aspect_ratio: the case compares two different wings");
  c.aspect_ratios = {c.wing.aspect_ratio, ar2};
  // --quick: the first aspect ratio only (both resolutions: the tolerances apply to the finer).
  if (quick) c.aspect_ratios.resize(1);
  const int n = c.wing.n_per_span,
            n_coarse = static_cast<int>(prm.integer("resolution.coarse_n_per_span"));
  if (n_coarse >= n)
    throw InputError(prm.where("resolution.coarse_n_per_span"),
                     "resolution.coarse_n_per_span = " + std::to_string(n_coarse) +
                         " must be below resolution.n_per_span = " + std::to_string(n));
  c.n_per_span = {n_coarse > 0 ? n_coarse : n / 2, n};
  c.tol_cl = prm.real("tolerance.cl");
  c.tol_cdi = prm.real("tolerance.cdi");
  c.tol_gamma = prm.real("tolerance.gamma");
  return c;
}

void run_elliptic(const Params& prm, scenario::RunContext& ctx) {
  const v::EllipticWingCase c = elliptic_case(prm, ctx.quick);
  const v::EllipticWingResult r = v::run_elliptic_wing(c, ctx.out, ctx.progress);
  auto& M = ctx.result.metrics;
  for (const v::EllipticWingRun& w : r.runs) {
    M[w.label] = outcome_json(w.outcome);
    if (w.refined) M[w.label]["converging"] = w.converging;
    if (w.finest)
      ctx.result.headline[w.label] = {{"CL/CL_prandtl", w.outcome.cl / w.outcome.cl_prandtl},
                                      {"CDi/CDi_prandtl", w.outcome.cdi / w.outcome.cdi_prandtl}};
  }
  ctx.result.reference = {
      {"CL", "Prandtl 2 pi alpha / (1 + 2/AR), within tolerance.cl at the finest resolution"},
      {"CDi", "CL^2 / (pi AR), within tolerance.cdi"},
      {"gamma", "elliptic Gamma0 sqrt(1 - (2y/b)^2), Gamma0 = 2 U S CL / (pi b), |2y/b| <= 0.9"},
      {"closure_int_omega", kClosureReference},
      {"tolerance.cl", c.tol_cl},
      {"tolerance.cdi", c.tol_cdi},
      {"tolerance.gamma", c.tol_gamma}};
  ctx.result.passed = r.passed;
}

void elliptic_kind(scenario::Kind& k, std::int64_t n, std::int64_t n_coarse,
                   const std::string& wake, double spans) {
  k.validation = true;
  wing_keys(k.schema, 8.0, n, wake, spans);
  k.schema.integer("resolution.coarse_n_per_span", n_coarse, {0, 1024},
                   "the coarser of the two resolutions, h = b / n (0: n_per_span / 2)");
  k.schema.real("wing.second_aspect_ratio", 6.0, {1, 50}, "",
                "the second wing of the case (differs from wing.aspect_ratio)");
  k.schema.real("tolerance.cl", 0.02, Schema::positive(), "", "relative, C_L vs Prandtl");
  k.schema.real("tolerance.cdi", 0.05, Schema::positive(), "", "relative, C_Di vs Prandtl");
  k.schema.real("tolerance.gamma", 0.03, Schema::positive(), "",
                "max |Gamma - elliptic| / Gamma0 for |2y/b| <= 0.9");
  k.run = run_elliptic;
}

FLAPSIM_REGISTER_KIND(elliptic_wing, [] {
  scenario::Kind k;
  k.name = "elliptic-wing";
  k.summary =
      "Elliptic wing, thin-airfoil polar: C_L, C_Di, Gamma(y) vs Prandtl at two resolutions";
  elliptic_kind(k, 96, 48, "prescribed", 5.0);
  return k;
}());

// The same wings immersed in the VPM flow (h = b/48 and b/64, 3 spans; ~17 min on 2 cores).
FLAPSIM_REGISTER_KIND(elliptic_wing_vpm, [] {
  scenario::Kind k;
  k.name = "elliptic-wing-vpm";
  k.summary = "Elliptic wings in the VPM flow: C_L, C_Di, Gamma(y) vs Prandtl, b/48 and b/64";
  elliptic_kind(k, 64, 48, "vpm", 3.0);
  return k;
}());

// ---- ll-remap ---------------------------------------------------------------------------------
void run_remap(const Params& prm, scenario::RunContext& ctx) {
  const v::LineRemapCase c{wing_spec(prm), prm.real("tolerance.force"), prm.real("tolerance.wake"),
                           prm.real("tolerance.wake_field")};
  const v::LineRemapResult r = v::run_line_remap(c, ctx.out, ctx.progress);
  auto& M = ctx.result.metrics;
  M["fixed"] = outcome_json(r.fixed);
  M["remapped"] = outcome_json(r.remapped);
  M["CL_rel_diff"] = r.cl_rel_diff;
  M["CDi_rel_diff"] = r.cdi_rel_diff;
  M["CL_history_max_rel_diff"] = r.cl_history_max_rel_diff;
  M["wake_probe_max_rel_diff"] = r.wake_probe_max_rel_diff;
  if (r.has_wake_field) {
    M["wake_impulse_rel_diff"] = r.wake_impulse_rel_diff;
    M["wake_vorticity_L2_rel_diff"] = r.wake_vorticity_l2_rel_diff;
  }
  ctx.result.reference = {{"forces", "remapped vs fixed within tolerance.force (relative)"},
                          {"wake",
                           "induced velocity on a rake b/2 behind the wing within "
                           "tolerance.wake of its maximum"},
                          {"tolerance.force", c.tol_force},
                          {"tolerance.wake", c.tol_wake}};
  ctx.result.passed = r.passed;
  ctx.result.headline = {{"CL_rel_diff", r.cl_rel_diff}, {"CDi_rel_diff", r.cdi_rel_diff}};
}

void remap_kind(scenario::Kind& k, std::int64_t n, const std::string& wake, double spans,
                double vpm_length) {
  k.validation = true;
  wing_keys(k.schema, 8.0, n, wake, spans, vpm_length);
  k.schema.real("tolerance.force", 0.01, Schema::positive(), "", "relative force difference");
  k.schema.real("tolerance.wake", 0.01, Schema::positive(), "",
                "wake-probe velocity difference / its maximum; VPM: also the relative "
                "difference of the wake's linear impulse");
  k.schema.real("tolerance.wake_field", 0.05, Schema::positive(), "",
                "VPM: L2 norm of the nodal vorticity difference / L2 norm of the fixed wake's");
  k.run = run_remap;
}

FLAPSIM_REGISTER_KIND(ll_remap, [] {
  scenario::Kind k;
  k.name = "ll-remap";
  k.summary = "Lifting line re-discretised every step: same forces and wake (appendix B)";
  remap_kind(k, 48, "prescribed", 5.0, 3.0);
  return k;
}());

// In the VPM flow at h = b/64 (2 spans in a 2.5-span domain; ~6 min on 2 cores).
FLAPSIM_REGISTER_KIND(ll_remap_vpm, [] {
  scenario::Kind k;
  k.name = "ll-remap-vpm";
  k.summary = "Lifting line re-discretised every step in the VPM flow: same forces and wake";
  remap_kind(k, 64, "vpm", 2.0, 2.5);
  return k;
}());

// ---- impulsive-start --------------------------------------------------------------------------
void run_impulsive(const Params& prm, scenario::RunContext& ctx) {
  const v::ImpulsiveStartCase c{wing_spec(prm), prm.real("check.s_min"), prm.real("tolerance.cl")};
  const v::ImpulsiveStartResult r = v::run_impulsive_start(c, ctx.out, ctx.progress);
  auto& M = ctx.result.metrics;
  M["run"] = outcome_json(r.run);
  nlohmann::json curve = nlohmann::json::array();
  for (const v::LiftBuildUp& p : r.curve) curve.push_back({p.s, p.phi, p.wagner});
  double phi_s5 = 0;
  for (const v::LiftBuildUp& p : r.samples) {
    M["phi_at_s" + std::to_string(static_cast<int>(p.s))] = {p.phi, p.wagner};
    if (p.s == 5.0) phi_s5 = p.phi;
  }
  M["curve_s_phi_wagner"] = curve;
  M["monotonic"] = r.monotonic;
  M["above_2d_wagner_after_s_min"] = r.above_wagner;
  M["max_below_wagner"] = r.max_below_wagner;
  ctx.result.reference = {
      {"steady", "C_L within tolerance.cl of Prandtl 2 pi alpha/(1 + 2/AR)"},
      {"build-up",
       "monotonic; for s = 2Ut/c >= check.s_min at or above the 2-D Wagner function "
       "(R.T. Jones approx.): a finite wing's shed wake lowers the lift less than in 2-D"},
      {"tolerance.cl", c.tol_cl}};
  ctx.result.passed = r.passed;
  ctx.result.headline = {{"phi_s5", phi_s5},
                         {"wagner_s5", v::wagner(5.0)},
                         {"CL/CL_prandtl", r.run.cl / r.run.cl_prandtl}};
}

void impulsive_kind(scenario::Kind& k, std::int64_t n, const std::string& wake, double spans) {
  k.validation = true;
  wing_keys(k.schema, 8.0, n, wake, spans);
  k.schema.real("tolerance.cl", 0.02, Schema::positive(), "", "steady C_L vs Prandtl, relative");
  k.schema.real("check.s_min", 4.0, Schema::nonneg(), "",
                "s = 2Ut/c from which the lift must be at or above the 2-D Wagner function");
  k.run = run_impulsive;
}

FLAPSIM_REGISTER_KIND(impulsive_start, [] {
  scenario::Kind k;
  k.name = "impulsive-start";
  k.summary = "Impulsively started elliptic wing: lift build-up vs Wagner, steady vs Prandtl";
  impulsive_kind(k, 48, "prescribed", 5.0);
  return k;
}());

// In the VPM flow at h = b/48 (3 spans; ~5 min on 2 cores).
FLAPSIM_REGISTER_KIND(impulsive_start_vpm, [] {
  scenario::Kind k;
  k.name = "impulsive-start-vpm";
  k.summary = "Impulsively started elliptic wing in the VPM flow: lift build-up vs Wagner";
  impulsive_kind(k, 48, "vpm", 3.0);
  return k;
}());

}  // namespace
}  // namespace flapsim::cases
