// Validation cases of the multibody engine: `multibody-energy` (energy conservation
// of a passive spring tree and the convergence order of its error with RK4),
// `multibody-inverse` (inverse dynamics of a forward-dynamics trajectory returns the applied
// torques; the mass matrix is symmetric positive definite and gives the kinetic energy) and
// `multibody-analytic` (physical pendulum period, torque-free axisymmetric precession rate).
// They run the experiments of validation/multibody_checks.hpp.
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/io/output.hpp"
#include "flapsim/multibody/samples.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/validation/multibody_checks.hpp"

namespace flapsim::cases {
namespace {

namespace mb = flapsim::multibody;
namespace val = flapsim::validation;
using scenario::Params;
using scenario::Schema;

scenario::Kind energy_kind() {
  scenario::Kind k;
  k.name = "multibody-energy";
  k.summary = "Passive spring tree: energy conserved, error converges at RK4's order (>= 3.7)";
  k.validation = true;
  k.schema.reals("tree.q0", std::vector<double>{0.8, -0.5, 0.1}, 3, {}, "rad, rad, m",
                 "initial coordinates (rod Ry, rod Rx, slider Tz) of samples::passive_tree");
  k.schema.reals("tree.qd0", std::vector<double>{0.0, 1.0, -0.5}, 3, {}, "rad/s, rad/s, m/s",
                 "initial rates");
  k.schema.real("time.duration", 2.0, Schema::positive(), "s", "integrated time");
  k.schema.real("time.dt", 0.01, Schema::positive(), "s", "coarsest RK4 step");
  k.schema.integer("time.levels", 3, {2, 8}, "number of step sizes (dt, dt/2, ...)");
  k.schema.real("check.min_order", val::kEnergyMinOrder, Schema::positive(), "",
                "minimum measured order (RK4 is 4; 0.3 margin for pre-asymptotic steps)");
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    const mb::Model m = mb::samples::passive_tree();
    mb::State s0(m);
    const auto& q0 = p.reals("tree.q0");
    const auto& qd0 = p.reals("tree.qd0");
    for (int i = 0; i < 3; ++i) s0.q[i] = q0[i], s0.qd[i] = qd0[i];
    const int levels = static_cast<int>(p.integer("time.levels"));
    const auto r =
        val::energy_convergence(m, s0, p.real("time.dt"), levels, p.real("time.duration"));
    auto& csv = ctx.out.timeseries({"t_s", "E_J", "E_error_J"});
    for (std::size_t i = 0; i < r.t.size(); ++i) csv.row({r.t[i], r.E[i], r.E[i] - r.E0});
    const double min_order = p.real("check.min_order");
    auto& mt = ctx.result.metrics;
    mt["E0_J"] = r.E0;
    mt["dt_s"] = r.dt;
    mt["max_energy_error_J"] = r.max_error;
    mt["order"] = r.order;
    ctx.result.reference["order"] = 4;
    ctx.result.reference["min_order"] = min_order;
    ctx.result.passed = val::passed(r, min_order);
    ctx.result.headline["energy_order"] = r.order.back();
  };
  return k;
}

scenario::Kind inverse_kind() {
  scenario::Kind k;
  k.name = "multibody-inverse";
  k.summary =
      "Random tree: inverse dynamics of a forward trajectory gives back the torques "
      "(1e-9); M SPD, ½q̇ᵀMq̇ = T";
  k.validation = true;
  k.schema.integer("tree.seed", 3, {0, 1000000}, "random tree seed (samples::random_tree)");
  k.schema.integer("tree.frames", 14, {2, 200}, "number of frames (= coordinates)");
  k.schema.integer("time.steps", 400, {1, 10000000}, "RK4 steps of the forward trajectory");
  k.schema.real("time.dt", 1e-3, Schema::positive(), "s", "RK4 step");
  k.schema.integer("check.every", 20, {1, 1000000}, "inverse dynamics at every n-th state");
  k.schema.integer("check.random_states", 10, {1, 100000}, "random states for the mass matrix");
  k.schema.real("check.torque_tolerance", val::kInverseTorqueTolerance, Schema::positive(), "",
                "max relative torque error (exact algorithms: round-off only)");
  k.schema.real("check.energy_tolerance", val::kInverseEnergyTolerance, Schema::positive(), "",
                "max relative |½q̇ᵀMq̇ − T| / T");
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    const auto r = val::inverse_check(static_cast<unsigned>(p.integer("tree.seed")),
                                      static_cast<int>(p.integer("tree.frames")),
                                      static_cast<int>(p.integer("time.steps")), p.real("time.dt"),
                                      static_cast<int>(p.integer("check.every")),
                                      static_cast<int>(p.integer("check.random_states")));
    const double tt = p.real("check.torque_tolerance"), te = p.real("check.energy_tolerance");
    auto& mt = ctx.result.metrics;
    mt["max_torque_error_rel"] = r.max_torque_error_rel;
    mt["max_mass_matrix_asymmetry_rel"] = r.max_asymmetry_rel;
    mt["min_mass_matrix_eigenvalue_rel"] = r.min_eigenvalue_rel;
    mt["max_kinetic_energy_error_rel"] = r.max_kinetic_error_rel;
    mt["trajectory_samples"] = r.trajectory_samples;
    mt["random_states"] = r.random_states;
    ctx.result.reference["torque_tolerance_rel"] = tt;
    ctx.result.reference["energy_tolerance_rel"] = te;
    ctx.result.reference["mass_matrix"] = "symmetric (1e-14) positive definite";
    ctx.result.passed = val::passed(r, tt, te);
    ctx.result.headline["max_torque_error_rel"] = r.max_torque_error_rel;
  };
  return k;
}

scenario::Kind analytic_kind() {
  scenario::Kind k;
  k.name = "multibody-analytic";
  k.summary = "Physical pendulum period and torque-free axisymmetric precession rate (1e-6)";
  k.validation = true;
  k.schema.real("pendulum.mass", 2.0, Schema::positive(), "kg", "rod mass");
  k.schema.real("pendulum.length", 1.0, Schema::positive(), "m", "rod length (pivot at one end)");
  k.schema.real("pendulum.radius", 0.03, Schema::positive(), "m", "rod radius");
  k.schema.real("pendulum.amplitude_deg", 0.0573, Schema::positive(), "deg",
                "release angle (the θ0²/16 correction is included)");
  k.schema.real("pendulum.gravity", 9.81, Schema::positive(), "m/s2", "gravity");
  k.schema.real("pendulum.dt", 1e-3, Schema::positive(), "s", "RK4 step");
  k.schema.real("top.It", 0.02, Schema::positive(), "kg m2", "transverse inertia");
  k.schema.real("top.Ia", 0.035, Schema::positive(), "kg m2", "axial inertia");
  k.schema.real("top.mass", 1.3, Schema::positive(), "kg", "mass");
  k.schema.real("top.spin", 9.0, Schema::positive(), "rad/s", "axial spin");
  k.schema.real("top.dt", 1e-3, Schema::positive(), "s", "RK4 step");
  k.schema.real("top.duration", 2.0, Schema::positive(), "s", "integrated time");
  k.schema.real("check.tolerance", val::kAnalyticTolerance, Schema::positive(), "",
                "max relative error");
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    const auto pend = val::pendulum_period(p.real("pendulum.mass"), p.real("pendulum.length"),
                                           p.real("pendulum.radius"),
                                           p.real("pendulum.amplitude_deg") * kDegToRad,
                                           p.real("pendulum.gravity"), p.real("pendulum.dt"));
    const auto top =
        val::torque_free_precession(p.real("top.It"), p.real("top.Ia"), p.real("top.mass"),
                                    p.real("top.spin"), p.real("top.dt"), p.real("top.duration"));
    const double tol = p.real("check.tolerance");
    auto& mt = ctx.result.metrics;
    mt["pendulum_period_s"] = pend.period;
    mt["pendulum_period_rel_error"] = pend.rel_error;
    mt["precession_rate_rad_s"] = top.rate;
    mt["precession_rate_rel_error"] = top.rel_error;
    auto& rf = ctx.result.reference;
    rf["pendulum_period_s"] = pend.reference;
    rf["pendulum_formula"] = "2 pi sqrt(I_pivot / (m g L_c)) (1 + theta0^2/16)";
    rf["precession_rate_rad_s"] = top.reference;
    rf["precession_formula"] = "|H_c| / I_t";
    rf["tolerance_rel"] = tol;
    ctx.result.passed = val::passed(pend, top, tol);
    ctx.result.headline["pendulum_period_s"] = pend.period;
    ctx.result.headline["precession_rate_rad_s"] = top.rate;
  };
  return k;
}

}  // namespace

FLAPSIM_REGISTER_KIND(multibody_energy, energy_kind());
FLAPSIM_REGISTER_KIND(multibody_inverse, inverse_kind());
FLAPSIM_REGISTER_KIND(multibody_analytic, analytic_kind());

}  // namespace flapsim::cases
