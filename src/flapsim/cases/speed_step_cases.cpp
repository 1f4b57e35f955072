// Scenario kind `ibis-speed-step` (paper section 5.2, figure 16): the domain moves at flow.speed
// (15 m/s); the bird flies at speed.v_start in it (14 m/s through the air) for speed.t_step,
// then the reference v_X ramps to speed.v_end (16 m/s) over speed.ramp and holds to
// speed.t_end. For the first control.hold_periods periods the bird is constrained to fly
// straight at v_start (X prescribed, Z and pitch locked) while the wake develops; the loops of
// figure 10 (cases/flight.hpp), designed around the 15 m/s equilibrium, then fly it. The grid
// follows the bird (20 m through the domain). Checks: mean v_X settled at v_end and v_Z at 0
// by the end; the peak |v_Z| and the pitch excursion are reported beside the paper's ~1 m/s and
// ~-30 deg. docs/control.md.
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "flapsim/cases/flight.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cases {
namespace {

namespace cp = flapsim::coupling;
using scenario::Params;
using scenario::Schema;

constexpr std::array<double, 4> kStepGait = {4.15, 4, 28.1, 38.4};  // as ibis-trim

void speed_step_keys(Schema& s) {
  flight_keys(s, kStepGait, 4);
  // The step asks for thrust far from the equilibrium: the pseudo-inverse over all four
  // parameters puts most of it into A_sY, whose thrust reverses past A_sY = 0, outside S's
  // range, and the loops wind up (docs/control.md, "Speed step"); A_sY held, they do not.
  s.set_default("control.allocate", std::string("hold-A_sY"));
  // After the step the bird climbs while v_Z returns; the climb's own lift loss (4.5 N s/m,
  // measured in this run at h = 5 cm) damps v_Z, and with the paper's gains the integral then
  // removes the error at k_I / c = 0.17 1/s instead of a (docs/control.md, "Speed step").
  s.set_default("control.vz_damping", 4.5);
  // The pitch held: freed, the ramp's thrust demand (A_sX to 48 deg) brings a nose-down moment
  // S does not predict there, and the bird is lost in the ramp (docs/control.md, "Speed step").
  s.set_default("control.free", std::string("x-z"));
  // No frozen-wake picture (figure 12 is of the trimmed wake): its slabs, kept for every
  // period, would make a long run's memory and checkpoints grow by 4 MB per period.
  s.set_default("wake.frozen", false);
  s.real("speed.v_start", -1.0, {-5, 5}, "m/s", "reference v_X in the domain before the step");
  s.real("speed.v_end", 1.0, {-5, 5}, "m/s", "reference v_X after the step");
  s.real("speed.t_step", 20.0, Schema::positive(), "s", "start of the ramp");
  s.real("speed.ramp", 2.0, Schema::positive(), "s", "duration of the ramp");
  s.real("speed.t_end", 40.0, Schema::positive(), "s", "end of the run");
  s.integer("speed.check_periods", 5, {1, 1000}, "the last periods the checks are made on");
  s.real("tolerance.velocity", 0.05, Schema::positive(), "m/s",
         "|mean v_X - v_end| and |mean v_Z| of each checked period <= this");
}

double v_reference(double t, double v0, double v1, double t0, double ramp) {
  if (t <= t0) return v0;
  if (t >= t0 + ramp) return v1;
  return v0 + (v1 - v0) * (t - t0) / ramp;
}

void run_ibis_speed_step(const Params& p, scenario::RunContext& ctx) {
  const double v0 = p.real("speed.v_start"), v1 = p.real("speed.v_end");
  const double t0 = p.real("speed.t_step"), ramp = p.real("speed.ramp");
  const double t_end = p.real("speed.t_end");
  if (!(t_end > t0 + ramp))
    throw InputError(p.where("speed.t_end"),
                     "the run must end after the ramp (speed.t_step + "
                     "speed.ramp)");
  const double T = 1.0 / p.real("gait.f");  // s
  FlightPlan plan;
  plan.hold_periods = static_cast<int>(p.integer("control.hold_periods"));
  plan.hold_trim = p.boolean("control.hold_trim");
  plan.periods = static_cast<int>(std::lround(t_end / T));
  if (plan.periods <= plan.hold_periods)
    throw InputError(p.where("speed.t_end"), "the run must be longer than the hold");
  plan.hold.role[bird::kBodyX] = multibody::Role::Prescribed;  // straight at v_start
  plan.hold.rate[bird::kBodyX] = v0;
  const double theta_ref = p.real("control.theta_ref") * kDegToRad;
  plan.reference = [=](double t) {
    return control::LongitudinalState{0, v_reference(t, v0, v1, t0, ramp), theta_ref};
  };
  const cp::RunSpec spec = flight_run_spec(p, "ibis-speed-step", plan.periods);
  const FlightResult f = fly(p, spec, plan, ctx);
  report_flight(f, ctx);

  auto& H = ctx.result.headline;
  auto& R = ctx.result;
  const bool flew = report_flown(f, plan, ctx);
  if (!flew) return;
  // The trim before the step (the last check_periods periods before t_step), after it (the
  // run's last ones), and the excursions from t_step on.
  const int nchk = static_cast<int>(p.integer("speed.check_periods"));
  int k_before = 0;
  for (const FlightPeriod& fp : f.periods)
    if (fp.t_end <= t0 + 1e-9) k_before = fp.period;
  const cp::PeriodMean mb = mean_of_last(f, nchk, k_before), ma = mean_of_last(f, nchk);
  double vx_err = 0, vz_err = 0, vz_peak = 0, vz_mean_peak = 0, th_lo = 1e300, th_hi = -1e300,
         thm_lo = 1e300, thm_hi = -1e300;
  for (const FlightPeriod& fp : f.periods) {
    if (fp.period > plan.periods - nchk)
      vx_err = std::max(vx_err, std::abs(fp.mean.vX - v1)),
      vz_err = std::max(vz_err, std::abs(fp.mean.vZ));
    if (fp.t_end <= t0) continue;
    vz_peak = std::max(vz_peak, fp.vZ_abs_max);
    vz_mean_peak = std::max(vz_mean_peak, std::abs(fp.mean.vZ));
    th_lo = std::min(th_lo, fp.pitch_min), th_hi = std::max(th_hi, fp.pitch_max);
    thm_lo = std::min(thm_lo, fp.mean.theta), thm_hi = std::max(thm_hi, fp.mean.theta);
  }
  // The pitch excursion: the period mean's largest departure from its trim before the step.
  const double exc = std::abs(thm_lo - mb.theta) > std::abs(thm_hi - mb.theta) ? thm_lo - mb.theta
                                                                               : thm_hi - mb.theta;
  const double W = f.ref.weight, U0 = spec.model.U0;
  auto trim_json = [&](const cp::PeriodMean& m, double v) {
    return nlohmann::json{{"airspeed_m_s", U0 + v},
                          {"vX_m_s", m.vX},
                          {"vZ_m_s", m.vZ},
                          {"theta_deg", m.theta * kRadToDeg},
                          {"P_W", m.P},
                          {"P_aero_W", m.P_aero},
                          {"P_dampers_W", m.P_dampers},
                          {"COT", m.P / (W * (U0 + v))},
                          {"FZ_N", m.FZ},
                          {"FX_N", m.FX}};
  };
  H["trim_before"] = trim_json(mb, v0);
  H["trim_after"] = trim_json(ma, v1);
  H["vZ_peak_m_s"] = vz_peak;
  H["vZ_mean_peak_m_s"] = vz_mean_peak;
  H["pitch_range_deg"] = {th_lo * kRadToDeg, th_hi * kRadToDeg};
  H["pitch_mean_excursion_deg"] = exc * kRadToDeg;
  R.add_row("trim before the step", fmt("v_X %.3g m/s, P %.4g W", mb.vX, mb.P),
            fmt("airspeed %.3g m/s; paper 26.66 W at 14 m/s", U0 + v0));
  R.add_row("trim after the step", fmt("v_X %.3g m/s, P %.4g W", ma.vX, ma.P),
            fmt("airspeed %.3g m/s; paper 38.63 W at 16 m/s", U0 + v1));
  R.add_row("peak |v_Z| after the step",
            fmt("%.3g m/s (period mean %.3g m/s)", vz_peak, vz_mean_peak), "paper ~1 m/s");
  R.add_row(
      "pitch excursion (period mean)", exc * kRadToDeg, "deg",
      fmt("instantaneous %.3g .. %.3g deg; paper ~-30 deg", th_lo * kRadToDeg, th_hi * kRadToDeg));
  const double tol = p.real("tolerance.velocity");
  R.check("v_X settled at v_end", vx_err <= tol,
          fmt("last %g periods: |v_X - %.3g| <= %.3g m/s (tolerance %.3g)", nchk, v1, vx_err, tol));
  R.check("v_Z settled at 0", vz_err <= tol,
          fmt("last %g periods: |v_Z| <= %.3g m/s (tolerance %.3g)", nchk, vz_err, tol));
  ctx.result.reference = {
      {"section 5.2", "v_X -1 -> +1 m/s; v_Z perturbation ~1 m/s, pitch ~-30 deg (figure 16)"},
      {"tolerance", "tolerance.velocity on the last speed.check_periods period means"}};
}

}  // namespace

FLAPSIM_REGISTER_KIND(ibis_speed_step, [] {
  scenario::Kind k;
  k.name = "ibis-speed-step";
  k.summary = "Ibis in free flight through a step of reference speed 14 -> 16 m/s (fig. 16)";
  k.validation = true;
  speed_step_keys(k.schema);
  k.run = run_ibis_speed_step;
  k.resumable = true;
  k.plan = [](const Params& p) {
    return coupled_plan(p, int(std::lround(p.real("speed.t_end") * p.real("gait.f"))));
  };
  k.plot_scripts = std::vector<std::string>({"plot_flight.py"});
  return k;
}());

}  // namespace flapsim::cases
