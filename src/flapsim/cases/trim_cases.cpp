// Scenario kind `ibis-trim` (paper section 5.1, figures 11-15): the bird held for
// control.hold_periods periods on a zero-mean-force gait, then freed in X, Z and pitch and
// trimmed by the loops of figure 10 (cases/flight.hpp) at the domain speed: the mean velocities
// go to zero and the pitch settles. Checks of the last trim.check_periods periods: |v_X|, |v_Z|
// small, the pitch steady, the mean forces balancing weight and body drag; the trajectory loop of
// figure 15 against the chord. docs/control.md.
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "flapsim/cases/flight.hpp"
#include "flapsim/io/output.hpp"

namespace flapsim::cases {
namespace {

namespace cp = flapsim::coupling;
using scenario::Params;
using scenario::Schema;

// The start gait: the default bird's fixed-body equilibrium at A_sY = 4 deg with the lines'
// forces only (ibis-equilibrium at h = 5 cm, polar.section_moment = false; docs/control.md).
constexpr std::array<double, 4> kTrimGait = {4.15, 4, 28.1, 38.4};

void trim_keys(Schema& s) {
  flight_keys(s, kTrimGait, 4);
  s.integer("trim.free_periods", 20, {1, 10000}, "periods flown free after the release");
  s.integer("trim.check_periods", 5, {1, 1000}, "the last periods the checks are made on");
  s.real("tolerance.velocity", 0.05, Schema::positive(), "m/s",
         "|mean v_X|, |mean v_Z| of each checked period <= this");
  s.real("tolerance.pitch_drift", 0.5, Schema::positive(), "deg",
         "|mean pitch - mean pitch check_periods earlier| <= this");
  s.real("tolerance.lift", 0.02, Schema::positive(), "", "|F_Z + W| <= this x W (checked mean)");
  s.real("tolerance.thrust", 0.05, Schema::positive(), "N",
         "|F_X + body drag| <= this (checked mean)");
}

/// Figure 15: the CG's path over the last period minus its mean motion (m), and its extents.
struct Loop {
  double dx = 0, dz = 0;  ///< m, peak-to-peak in X and Z
};
Loop trajectory_loop(const cp::LastPeriod& l, double vX, double vZ, double T) {
  Loop L;
  const std::size_t n = l.x_cg.size();
  if (n < 2) return L;
  double x0 = 1e300, x1 = -1e300, z0 = 1e300, z1 = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = (l.t_over_T[i] - l.t_over_T[0]) * T;
    const double x = l.x_cg[i] - l.x_cg[0] - vX * t, z = l.z_cg[i] - l.z_cg[0] - vZ * t;
    x0 = std::min(x0, x), x1 = std::max(x1, x), z0 = std::min(z0, z), z1 = std::max(z1, z);
  }
  L.dx = x1 - x0, L.dz = z1 - z0;
  return L;
}

void run_ibis_trim(const Params& p, scenario::RunContext& ctx) {
  const int hold = static_cast<int>(p.integer("control.hold_periods"));
  const int free = static_cast<int>(p.integer("trim.free_periods"));
  const int nchk = std::min<int>(static_cast<int>(p.integer("trim.check_periods")), free - 1);
  FlightPlan plan;
  plan.hold_periods = hold;
  plan.hold_trim = p.boolean("control.hold_trim");
  plan.periods = hold + free;
  const double theta_ref = p.real("control.theta_ref") * kDegToRad;
  plan.reference = [theta_ref](double) { return control::LongitudinalState{0, 0, theta_ref}; };
  const cp::RunSpec spec = flight_run_spec(p, "ibis-trim", plan.periods);
  const FlightResult f = fly(p, spec, plan, ctx);
  report_flight(f, ctx);

  auto& H = ctx.result.headline;
  auto& R = ctx.result;
  const bool flew = report_flown(f, plan, ctx);
  if (!flew || nchk < 1) return;
  // The last nchk periods, and the pitch nchk periods before the last.
  const double tol_v = p.real("tolerance.velocity");
  double vx = 0, vz = 0;
  for (int k = 0; k < nchk; ++k) {
    const cp::PeriodMean& m = f.periods[f.periods.size() - 1 - k].mean;
    vx = std::max(vx, std::abs(m.vX)), vz = std::max(vz, std::abs(m.vZ));
  }
  const cp::PeriodMean& last = f.periods.back().mean;
  const double drift =
      std::abs(last.theta - f.periods[f.periods.size() - 1 - nchk].mean.theta) * kRadToDeg;
  const cp::PeriodMean m = mean_of_last(f, nchk);
  const double W = f.ref.weight;
  const Loop loop = trajectory_loop(f.run.last, last.vX, last.vZ, 1.0 / spec.model.gait.f);
  const VecX q = f.periods.back().q;
  H["trim"] = {{"q_deg", {q[0] * kRadToDeg, q[1] * kRadToDeg, q[2] * kRadToDeg, q[3] * kRadToDeg}},
               {"theta_deg", m.theta * kRadToDeg},
               {"vX_m_s", m.vX},
               {"vZ_m_s", m.vZ},
               {"FZ_N", m.FZ},
               {"FX_N", m.FX},
               {"FX_body_N", m.FX_body},
               {"MY_Nm", m.MY + m.MY_weight},
               {"P_W", m.P},
               {"P_aero_W", m.P_aero},
               {"P_dampers_W", m.P_dampers},
               {"COT", m.P / (W * spec.model.U0)},
               {"loop_dx_m", loop.dx},
               {"loop_dz_m", loop.dz},
               {"cbar_m", f.run.cbar},
               {"periods_averaged", nchk}};
  R.add_row("trimmed gait",
            fmt("q0_sY %.3g, A_sY %.3g, A_sX %.3g, q0_sZ %.3g", q[0] * kRadToDeg, q[1] * kRadToDeg,
                q[2] * kRadToDeg, q[3] * kRadToDeg) +
                " deg",
            fmt("pitch %.3g deg", m.theta * kRadToDeg));
  R.add_row("trimmed power", m.P, "W",
            fmt("air %.4g W, feather dampers %.3g W; paper 33.79 W", m.P_aero, m.P_dampers));
  R.add_row("trajectory loop (fig. 15)", fmt("%.3g x %.3g cm", loop.dx * 100, loop.dz * 100),
            fmt("X x Z peak to peak; mean chord %.3g cm", f.run.cbar * 100));
  R.check("|mean v_X|, |mean v_Z| over the last periods", vx <= tol_v && vz <= tol_v,
          fmt("max %.3g, %.3g m/s (<= %.3g)", vx, vz, tol_v));
  if (p.string("control.free") == "x-z")
    R.add_row("pitch", "held", "control.free = x-z: the pitch is locked, not trimmed");
  else
    R.check("pitch steady", drift <= p.real("tolerance.pitch_drift"),
            fmt("mean pitch moved %.3g deg over %g periods (<= %.3g)", drift, nchk,
                p.real("tolerance.pitch_drift")));
  R.check("lift = weight", std::abs(m.FZ + W) <= p.real("tolerance.lift") * W,
          fmt("F_Z %.4g N, W %.4g N (within %.3g %%)", m.FZ, W, 100 * p.real("tolerance.lift")));
  R.check("line thrust = body drag", std::abs(m.FX + m.FX_body) <= p.real("tolerance.thrust"),
          fmt("F_X %.4g N, body drag %.4g N (<= %.3g N)", m.FX, -m.FX_body,
              p.real("tolerance.thrust")));
  // Section 5.1: the loop is "small compared to the size of the flier" (c-bar 0.18 m).
  R.check("trajectory loop smaller than the mean chord", std::max(loop.dx, loop.dz) < f.run.cbar,
          fmt("%.3g m against %.3g m", std::max(loop.dx, loop.dz), f.run.cbar));
  ctx.result.reference = {
      {"section 5.1", "trimmed at 15 m/s: 33.79 W (table 3); loop small against c-bar 0.18 m"},
      {"tolerance", "velocity, pitch drift, lift and thrust: the tolerance.* keys"}};
}

}  // namespace

FLAPSIM_REGISTER_KIND(ibis_trim, [] {
  scenario::Kind k;
  k.name = "ibis-trim";
  k.summary = "Ibis in free flight trimmed by the PI/PID loops of fig. 10 (section 5.1)";
  k.validation = true;
  trim_keys(k.schema);
  k.run = run_ibis_trim;
  k.resumable = true;
  k.plan = [](const Params& p) {
    return coupled_plan(p, int(p.integer("control.hold_periods") + p.integer("trim.free_periods")));
  };
  k.plot_scripts =
      std::vector<std::string>({"plot_flight.py", "plot_coupling.py", "render_wake.py"});
  return k;
}());

}  // namespace flapsim::cases
