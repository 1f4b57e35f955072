// Validation cases of the vortex particle-mesh solver, run by `flapsim validate` and `flapsim
// run`. Each reads its keys into the case of the validation library and runs it there
// (vortex_ring.hpp, diffusion.hpp, outflow.hpp, reprojection.hpp: the same runs as tests/vpm):
//   vortex-ring   translation speed vs Saffman's Gaussian-core formula (3%), circulation and
//                 impulse conserved (1%)
//   diffusion     Lamb-Oseen column: peak vorticity and circulation profile (1%)
//   outflow       a ring blown out through the outlet: < 1% of its impulse left, no growth
//   reprojection  max|div omega| at round-off relative to max|omega|/h afterwards
//   high-re-ring  Re = 2e5, air, h of centimetres, perturbed ring: bounded, energy never rising
//                 by more than 0.5%
// The time-stepping cases write timeseries.csv (one row per step: energy, enstrophy, impulse,
// ...) and, every output.field_interval steps, fields/flow_*.vti on the grid nodes with the
// vorticity (1/s), its magnitude, the velocity including the free stream (m/s) and the
// Q-criterion (1/s^2) (validation/vpm_observer.hpp).
#include <cmath>
#include <string>

#include "flapsim/core/air.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/validation/diffusion.hpp"
#include "flapsim/validation/outflow.hpp"
#include "flapsim/validation/reprojection.hpp"
#include "flapsim/validation/vortex_ring.hpp"

namespace flapsim::cases {
namespace {

using scenario::Params;
using scenario::Schema;
using namespace flapsim::vpm;
using namespace flapsim::validation;

void output_keys(Schema& s, long interval) {
  s.integer("output.field_interval", interval, {0, 1e9}, "steps between VTK field files (0: none)");
}

void solver_keys(Schema& s, const std::string& reg, double sigma = 0.5) {
  s.string("vpm.kernel", std::string("M4p"), {"M4p", "M6p"}, "particle-mesh interpolation kernel");
  s.string("vpm.green", std::string("Hej6"), {"Hej2", "Hej4", "Hej6", "Hej8"},
           "regularised Green's function of the Poisson solver");
  s.real("vpm.eps_over_h", 2.0, Schema::positive(), "", "Green's function smoothing / h");
  s.integer("vpm.remesh_interval", 1, {1, 1000}, "steps between remeshings");
  s.integer("vpm.reproject_interval", 20, {1, 100000}, "steps between reprojections");
  s.real("vpm.drop_threshold", 1e-8, {0.0, 0.1}, "",
         "relative strength below which remeshed particles are dropped");
  s.string("vpm.regularisation", reg, {"none", "filter"}, "regularisation / subgrid model");
  s.integer("vpm.filter_interval", 1, {1, 1000}, "steps between filter applications");
  s.real("vpm.filter_sigma", sigma, {0.0, 1.0}, "",
         "filter strength (transfer 1 - sigma sin^4(kh/2))");
}

VpmOptions solver_options(const Params& p) {
  VpmOptions o;
  o.kernel = p.string("vpm.kernel") == "M6p" ? Kernel::M6p : Kernel::M4p;
  const std::string g = p.string("vpm.green");
  o.green = g == "Hej2"   ? GreenKernel::Hej2
            : g == "Hej4" ? GreenKernel::Hej4
            : g == "Hej8" ? GreenKernel::Hej8
                          : GreenKernel::Hej6;
  o.eps_over_h = p.real("vpm.eps_over_h");
  o.remesh_interval = static_cast<int>(p.integer("vpm.remesh_interval"));
  o.reproject_interval = static_cast<int>(p.integer("vpm.reproject_interval"));
  o.drop_threshold = p.real("vpm.drop_threshold");
  o.regularisation =
      p.string("vpm.regularisation") == "filter" ? Regularisation::Filter : Regularisation::None;
  o.filter_interval = static_cast<int>(p.integer("vpm.filter_interval"));
  o.filter_sigma = p.real("vpm.filter_sigma");
  return o;
}

// Time series, progress and VTK fields of a run through ctx (validation/vpm_observer.hpp).
StepObserver recorder(scenario::RunContext& ctx, const Params& p, long total_steps) {
  return vpm_recorder(ctx.out, ctx.progress, p.integer("output.field_interval"), total_steps);
}

scenario::Kind vortex_ring_kind() {
  scenario::Kind k;
  k.name = "vortex-ring";
  k.summary =
      "Thin Gaussian-core vortex ring: translation speed vs Saffman (3%), Gamma and I kept (1%)";
  k.validation = true;
  k.schema.integer("grid.n", 64, {16, 1024}, "nodes across the ring's box (2 (R + 3a + 0.15R))");
  k.schema.real("ring.radius", 1.0, Schema::positive(), "m", "ring radius R");
  k.schema.real("ring.core", 0.2, Schema::positive(), "m",
                "Gaussian core radius a, omega ~ exp(-s^2/a^2)");
  k.schema.real("ring.circulation", 1.0, Schema::positive(), "m2/s", "circulation Gamma");
  k.schema.real("flow.viscosity", 0.0, Schema::nonneg(), "m2/s", "kinematic viscosity");
  k.schema.real("time.dt", 0.08, Schema::positive(), "s", "time step");
  k.schema.real("time.travel", 1.1, Schema::positive(), "", "distance travelled, in ring radii");
  k.schema.boolean("frame.moving", true, "domain frame moves with the ring (u_inf = -U_Saffman)");
  k.schema.real("check.speed_tolerance", RingCase{}.speed_tolerance, Schema::positive(), "",
                "max |U/U_Saffman - 1|");
  k.schema.real("check.conservation_tolerance", RingCase{}.conservation_tolerance,
                Schema::positive(), "", "max relative change of Gamma and I");
  solver_keys(k.schema, "none");
  output_keys(k.schema, 0);
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    RingCase c;
    c.n = static_cast<int>(p.integer("grid.n"));
    c.R = p.real("ring.radius");
    c.a = p.real("ring.core");
    c.gamma = p.real("ring.circulation");
    c.nu = p.real("flow.viscosity");
    c.dt = p.real("time.dt");
    c.travel = p.real("time.travel");
    c.moving_frame = p.boolean("frame.moving");
    c.base = solver_options(p);
    c.speed_tolerance = p.real("check.speed_tolerance");
    c.conservation_tolerance = p.real("check.conservation_tolerance");
    const RingResult r = run_vortex_ring(c, recorder(ctx, p, c.steps()));
    ctx.progress.finish();
    auto& m = ctx.result.metrics;
    m["speed_measured"] = r.speed_measured;
    m["speed_reference"] = r.speed_reference;
    m["rel_error"] = r.rel_error;
    m["circulation_rel_change"] = r.circulation_rel_change;
    m["impulse_rel_change"] = r.impulse_rel_change;
    m["energy_rel_change"] = r.energy_rel_change;
    m["a_over_h"] = r.a_over_h;
    m["steps"] = r.steps;
    m["max_lcfl"] = r.max_lcfl;
    ctx.result.reference["speed_reference"] =
        "Saffman (1970): U = Gamma/(4 pi R) (ln(8R/a) - 0.557966), Gaussian core exp(-s^2/a^2)";
    ctx.result.reference["speed_tolerance"] = c.speed_tolerance;
    ctx.result.reference["conservation_tolerance"] = c.conservation_tolerance;
    ctx.result.passed = r.passed;
    ctx.result.headline["rel_error"] = r.rel_error;
  };
  return k;
}

scenario::Kind diffusion_kind() {
  scenario::Kind k;
  k.name = "diffusion";
  k.summary = "Lamb-Oseen column (periodic axis): peak vorticity and circulation profile (1%)";
  k.validation = true;
  k.schema.integer("grid.n", 48, {16, 1024}, "nodes across x and y (unbounded)");
  k.schema.integer("grid.nz", 8, {4, 1024}, "nodes along the periodic z axis");
  k.schema.real("grid.size", 2.0, Schema::positive(), "m", "box side in x and y");
  k.schema.real("vortex.circulation", 1.0, Schema::positive(), "m2/s", "circulation Gamma");
  k.schema.real("vortex.sigma0", 0.2, Schema::positive(), "m", "initial core radius");
  k.schema.real("flow.viscosity", 0.01, Schema::positive(), "m2/s", "kinematic viscosity");
  k.schema.real("time.end", 1.0, Schema::positive(), "s", "duration");
  k.schema.real("time.dt", 0.02, Schema::positive(), "s", "time step");
  k.schema.real("check.tolerance", DiffusionCase{}.tolerance, Schema::positive(), "",
                "max relative error");
  solver_keys(k.schema, "none");
  output_keys(k.schema, 0);
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    DiffusionCase c;
    c.n = static_cast<int>(p.integer("grid.n"));
    c.nz = static_cast<int>(p.integer("grid.nz"));
    c.L = p.real("grid.size");
    c.gamma = p.real("vortex.circulation");
    c.sigma0 = p.real("vortex.sigma0");
    c.nu = p.real("flow.viscosity");
    c.t_end = p.real("time.end");
    c.dt = p.real("time.dt");
    c.base = solver_options(p);
    c.tolerance = p.real("check.tolerance");
    const DiffusionResult r = run_diffusion(c, recorder(ctx, p, c.steps()));
    ctx.progress.finish();
    auto& m = ctx.result.metrics;
    m["peak_measured"] = r.peak_measured;
    m["peak_reference"] = r.peak_reference;
    m["peak_rel_error"] = r.peak_rel_error;
    m["radii"] = r.radii;
    m["circulation_measured"] = r.circulation_measured;
    m["circulation_reference"] = r.circulation_reference;
    m["circulation_max_rel_error"] = r.circulation_max_rel_error;
    ctx.result.reference["model"] =
        "Lamb-Oseen: omega = Gamma/(pi s^2) exp(-r^2/s^2), s^2 = sigma0^2 + 4 nu t";
    ctx.result.reference["tolerance"] = c.tolerance;
    ctx.result.passed = r.passed;
    ctx.result.headline["peak_rel_error"] = r.peak_rel_error;
  };
  return k;
}

scenario::Kind outflow_kind() {
  scenario::Kind k;
  k.name = "outflow";
  k.summary =
      "Ring blown through the outlet: < 1% of its impulse left, nothing grows, no reflection";
  k.validation = true;
  k.schema.integer("grid.n", 32, {16, 1024}, "nodes across y and z");
  k.schema.real("ring.radius", 0.5, Schema::positive(), "m", "ring radius");
  k.schema.real("ring.core", 0.15, Schema::positive(), "m", "Gaussian core radius");
  k.schema.real("ring.circulation", 1.0, Schema::positive(), "m2/s", "circulation");
  k.schema.real("flow.speed", 1.0, Schema::positive(), "m/s", "free stream speed U0 (along -X)");
  k.schema.real("outflow.length", 1.0, Schema::positive(), "m", "outflow zone length");
  k.schema.real("outflow.rate", 20.0, Schema::positive(), "1/s",
                "damping rate at the end of the zone");
  k.schema.real("time.end", 4.0, Schema::positive(), "s", "duration");
  k.schema.real("time.dt", 0.05, Schema::positive(), "s", "time step");
  solver_keys(k.schema, "none");
  output_keys(k.schema, 0);
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    OutflowCase c;
    c.n = static_cast<int>(p.integer("grid.n"));
    c.R = p.real("ring.radius");
    c.a = p.real("ring.core");
    c.gamma = p.real("ring.circulation");
    c.U = p.real("flow.speed");
    c.zone = p.real("outflow.length");
    c.rate = p.real("outflow.rate");
    c.t_end = p.real("time.end");
    c.dt = p.real("time.dt");
    c.base = solver_options(p);
    const OutflowResult r = run_outflow(c, recorder(ctx, p, c.steps()));
    ctx.progress.finish();
    auto& m = ctx.result.metrics;
    m["impulse_remaining"] = r.impulse_remaining;
    m["energy_remaining"] = r.energy_remaining;
    m["impulse_rise_after_exit"] = r.impulse_rise_after_exit;
    m["energy_rise_after_exit"] = r.energy_rise_after_exit;
    m["upstream_max_vorticity"] = r.upstream_max_vorticity;
    auto& rf = ctx.result.reference;
    rf["impulse_remaining_max"] = c.impulse_remaining_max;
    rf["impulse_rise_after_exit_max"] = c.impulse_rise_max;
    rf["energy_rise_after_exit_max"] = c.energy_rise_max;
    rf["upstream_max_vorticity_max"] = c.upstream_vorticity_max;
    ctx.result.passed = r.passed;
    ctx.result.headline["impulse_remaining"] = r.impulse_remaining;
  };
  return k;
}

scenario::Kind reprojection_kind() {
  scenario::Kind k;
  k.name = "reprojection";
  k.summary = "Reprojection: max|div omega| at round-off relative to max|omega|/h, ring kept";
  k.validation = true;
  k.schema.integer("grid.n", 40, {16, 512}, "nodes per axis");
  k.schema.string("vpm.reprojection", std::string("curl"), {"curl", "gradient"},
                  "reprojection method");
  k.schema.real("check.div_tolerance", ReprojectionCase{}.div_tolerance, Schema::positive(), "",
                "max|div omega| / (max|omega|/h) after");
  k.schema.real("check.residual_tolerance", ReprojectionCase{}.residual_tolerance,
                Schema::positive(), "",
                "max|omega - ring| after, as a share of the pollution before");
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    ReprojectionCase c;
    c.n = static_cast<int>(p.integer("grid.n"));
    c.method = p.string("vpm.reprojection") == "gradient" ? ReprojectionMethod::Gradient
                                                          : ReprojectionMethod::Curl;
    c.div_tolerance = p.real("check.div_tolerance");
    c.residual_tolerance = p.real("check.residual_tolerance");
    const ReprojectionResult r = run_reprojection(c);
    auto& m = ctx.result.metrics;
    m["div_before"] = r.div_before;
    m["div_after"] = r.div_after;
    m["pollution"] = r.pollution;
    m["residual"] = r.residual;
    ctx.result.reference["div_tolerance"] = c.div_tolerance;
    ctx.result.reference["residual_tolerance"] = c.residual_tolerance;
    ctx.result.passed = r.passed;
    ctx.result.headline["div_after"] = r.div_after;
  };
  return k;
}

scenario::Kind high_re_kind() {
  scenario::Kind k;
  k.name = "high-re-ring";
  k.summary = "Perturbed ring at Re = 2e5 (air, h of cm): bounded, energy never rising by > 0.5%";
  k.validation = true;
  k.schema.integer("grid.n", 40, {16, 1024}, "nodes across the ring's box");
  k.schema.real("ring.radius", 0.3, Schema::positive(), "m", "ring radius");
  k.schema.real("ring.core", 0.06, Schema::positive(), "m", "Gaussian core radius");
  k.schema.real("ring.reynolds", 2e5, Schema::positive(), "", "Gamma / nu");
  k.schema.real("ring.perturbation", 0.02, Schema::nonneg(), "",
                "relative core-radius perturbation, modes 2..7");
  k.schema.real("flow.viscosity", kAirViscosity, Schema::positive(), "m2/s",
                "kinematic viscosity (air)");
  k.schema.real("time.turnovers", 8.0, Schema::positive(), "",
                "duration in core turnover times 4 pi/omega_0");
  k.schema.real("time.dt", 0.0, Schema::nonneg(), "s", "time step (0: 0.6/omega_0)");
  k.schema.real("check.energy_rise", HighReCase{}.energy_rise_tolerance, Schema::positive(), "",
                "max rise of E over its running minimum");
  solver_keys(k.schema, "filter", 0.25);
  output_keys(k.schema, 0);
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    HighReCase c;
    c.n = static_cast<int>(p.integer("grid.n"));
    c.R = p.real("ring.radius");
    c.a = p.real("ring.core");
    c.re = p.real("ring.reynolds");
    c.amp = p.real("ring.perturbation");
    c.nu = p.real("flow.viscosity");
    c.turnovers = p.real("time.turnovers");
    c.dt = p.real("time.dt");
    c.base = solver_options(p);
    c.energy_rise_tolerance = p.real("check.energy_rise");
    const HighReResult r = run_high_re_ring(c, recorder(ctx, p, 0));
    ctx.progress.finish();
    auto& m = ctx.result.metrics;
    m["max_energy_rise"] = r.max_energy_rise;
    m["energy_change"] = r.energy_change;
    m["enstrophy_ratio"] = r.enstrophy_ratio;
    m["max_vorticity_ratio"] = r.max_vorticity_ratio;
    m["h_m"] = r.h;
    m["gamma_m2_s"] = r.gamma;
    m["dt_s"] = r.dt;
    m["steps"] = r.steps;
    ctx.result.reference["energy_rise_max"] = c.energy_rise_tolerance;
    ctx.result.reference["regularisation"] = p.string("vpm.regularisation");
    ctx.result.passed = r.passed;
    ctx.result.headline["max_energy_rise"] = r.max_energy_rise;
  };
  return k;
}

}  // namespace

FLAPSIM_REGISTER_KIND(vpm_vortex_ring, vortex_ring_kind());
FLAPSIM_REGISTER_KIND(vpm_diffusion, diffusion_kind());
FLAPSIM_REGISTER_KIND(vpm_outflow, outflow_kind());
FLAPSIM_REGISTER_KIND(vpm_reprojection, reprojection_kind());
FLAPSIM_REGISTER_KIND(vpm_high_re_ring, high_re_kind());

}  // namespace flapsim::cases
