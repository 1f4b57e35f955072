// Scenario kind `ibis-identify` (paper section 4.2, figure 9): the body held fixed, each of the
// four gait parameters q = [q0_sY, A_sY, A_sX, q0_sZ] at identify.points values around a base
// gait (the others at the base), one coupled run per gait, the period means (eq. 7) of
// F = [F_Z, F_X, M_Y] over period identify.period, and a least-squares line per output and
// parameter: the sensitivity matrix S of eq. 8 (control/sensitivity.hpp) with the R² of every
// fit. docs/control.md. The fixed-body equilibrium (`ibis-equilibrium`) is in
// equilibrium_cases.cpp; both share control_cases.hpp.
// M_Y is the lines' moment about the CoG plus the wings' weight about it (StepReport::
// moment_weight_cog): the moment a free body must balance. Frame I, Z down: lift = -F_Z.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/cases/control_cases.hpp"
#include "flapsim/control/sensitivity.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/scenario/kind.hpp"

namespace flapsim::cases {

namespace cp = flapsim::coupling;
namespace fc = flapsim::control;
using scenario::Params;
using scenario::Schema;

const char* const kGaitParamName[4] = {"q0_sY", "A_sY", "A_sX", "q0_sZ"};

void controlled_bird_keys(Schema& s, const std::array<double, 4>& gait_deg) {
  flow_keys(s);
  gravity_key(s, 9.81);
  anatomy_keys(s);
  body_keys(s);
  gait_keys(s, gait_deg);
  polar_keys(s);
  resolution_keys(s);
  domain_keys(s);
}

cp::RunSpec controlled_run_spec(const Params& p, const std::string& label) {
  cp::RunSpec s;
  s.model = coupling_from(p);
  s.resolution = resolution_from(p);
  s.domain = domain_from(p);
  s.output.full = false;  // period means are the result: no VTK, fields or snapshots
  s.label = label;
  return s;
}

VecX gait_vector(const bird::GaitParams& g) {
  VecX q(4);
  q << g.q0_sY, g.A_sY, g.A_sX, g.q0_sZ;
  return q;
}

bird::GaitParams gait_params(const VecX& q, double f_Hz) { return {q[0], q[1], q[2], q[3], f_Hz}; }

VecX force_vector(const cp::PeriodMean& m) {
  VecX F(3);
  F << m.FZ, m.FX, m.MY + m.MY_weight;
  return F;
}

Reference reference_of(const cp::RunResult& r, const Params& p) {
  Reference ref;
  const FlowParams flow = flow_from(p);
  ref.q = 0.5 * flow.rho * flow.U0 * flow.U0;
  ref.S = r.S;
  ref.cbar = r.cbar;
  ref.weight = r.mass * p.real("gravity");
  ref.body_drag = r.body_drag;
  return ref;
}

VecX force_target(const Reference& ref) {
  VecX t(3);
  t << -ref.weight, ref.body_drag, 0.0;  // lift = weight, line thrust = body drag, no moment
  return t;
}

std::string fmt(const char* f, double a, double b, double c, double d) {
  char buf[240];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

void write_json(io::Output& out, const std::string& name, const nlohmann::json& j) {
  std::ofstream f(out.path(name));
  f << j.dump(2) << "\n";
  if (!f) throw RunError(-1, "I/O", "cannot write " + out.path(name));
}

namespace {

void identify_keys(Schema& s) {
  // The base gait: near the fixed-body equilibrium of the default bird at A_sY = 5 deg.
  controlled_bird_keys(s, {5, 5, 40, 30});
  s.integer("identify.points", 3, {3, 9}, "values of each parameter (symmetric about the base)");
  s.reals("identify.steps", std::vector<double>{2, 2, 4, 4}, 4, Schema::positive(), "deg",
          "spacing of the values of q0_sY, A_sY, A_sX, q0_sZ");
  s.integer("identify.period", 4, {1, 100},
            "the period whose means are used (section 4.2: the 4th; the wake has developed)");
  s.real("tolerance.r2", 0.95, {0, 1}, "",
         "R^2 of every fit the trim relies on (a slope whose effect over the step exceeds the "
         "equilibrium tolerance) must reach this");
  s.real("tolerance.force", 0.01, Schema::positive(), "",
         "equilibrium tolerance of F_Z, F_X as a fraction of the weight (sets which fits "
         "matter)");
  s.real("tolerance.moment", 0.01, Schema::positive(), "N*m", "equilibrium tolerance of M_Y");
}

struct IdentifyRun {
  int parameter = -1;  ///< swept parameter (-1: the base gait)
  double offset = 0;   ///< rad from the base
  VecX q, F;           ///< gait (rad), period means (N, N, N m)
  double MY_aero = 0, P = 0;
};

void run_ibis_identify(const Params& p, scenario::RunContext& ctx) {
  const cp::RunSpec base = controlled_run_spec(p, "ibis-identify");
  const int period = static_cast<int>(p.integer("identify.period"));
  const int n = static_cast<int>(p.integer("identify.points"));
  const auto& step_deg = p.reals("identify.steps");
  const VecX q_base = gait_vector(base.model.gait);
  // The gaits: the base, then per parameter the values k - (n-1)/2 steps off it (k != middle).
  std::vector<IdentifyRun> runs{{-1, 0.0, q_base, VecX(), 0, 0}};
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < n; ++k) {
      const double off = (k - 0.5 * (n - 1)) * step_deg[j] * kDegToRad;
      if (off == 0.0) continue;
      VecX q = q_base;
      q[j] += off;
      runs.push_back({j, off, q, VecX(), 0, 0});
    }
  // One run after the other on all threads: on 2 cores as fast as two single-thread runs side
  // by side (docs/control.md), and the results do not depend on how the runs are scheduled.
  Reference ref;
  cp::SolverHealth health;
  double wall = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    IdentifyRun& R = runs[r];
    cp::RunSpec s = base;
    s.model.gait = gait_params(R.q, base.model.gait.f);
    s.periods = period;
    s.output.series = "timeseries_" + std::to_string(r);
    s.label = "ibis-identify " + std::to_string(r + 1) + "/" + std::to_string(runs.size());
    const cp::RunResult res = cp::run_coupled(s, ctx.out, ctx.progress);
    if (res.status != cp::Status::ok || int(res.periods.size()) < period)
      throw RunError(res.steps, "ibis-identify run " + std::to_string(r), res.status_detail);
    if (r == 0) ref = reference_of(res, p);
    R.F = force_vector(res.periods[period - 1]);
    R.MY_aero = res.periods[period - 1].MY;
    R.P = res.periods[period - 1].P;
    health.unconverged_steps += res.health.unconverged_steps;
    wall += res.wall_s;
  }
  // S by regression, one sweep per parameter (the base is a point of every sweep).
  std::vector<fc::Sweep> sweeps(4);
  for (int j = 0; j < 4; ++j) sweeps[j].parameter = j;
  for (const IdentifyRun& R : runs)
    for (int j = 0; j < 4; ++j)
      if (R.parameter == j || R.parameter < 0) {
        sweeps[j].values.push_back(R.q[j]);
        sweeps[j].forces.push_back(R.F);
      }
  const fc::Sensitivity sens = fc::sensitivity_matrix(sweeps, 4);

  // Outputs: the runs' means, S with units, the fits.
  io::CsvWriter& csv =
      ctx.out.timeseries({"run", "parameter", "q0_sY_deg", "A_sY_deg", "A_sX_deg", "q0_sZ_deg",
                          "FZ_N", "FX_N", "MY_Nm", "MY_aero_Nm", "P_W", "CZ", "CX", "CM"},
                         "identify");
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const IdentifyRun& R = runs[r];
    csv.row({double(r), double(R.parameter), R.q[0] * kRadToDeg, R.q[1] * kRadToDeg,
             R.q[2] * kRadToDeg, R.q[3] * kRadToDeg, R.F[0], R.F[1], R.F[2], R.MY_aero, R.P,
             R.F[0] / (ref.q * ref.S), R.F[1] / (ref.q * ref.S),
             R.F[2] / (ref.q * ref.S * ref.cbar)});
  }
  const char* const rows[3] = {"F_Z", "F_X", "M_Y"};
  const char* const units[3] = {"N/deg", "N/deg", "N*m/deg"};
  nlohmann::json S_deg = nlohmann::json::array(), S_rad = nlohmann::json::array(),
                 R2 = nlohmann::json::array(), F0 = nlohmann::json::array();
  {
    io::CsvWriter& scsv =
        ctx.out.timeseries({"row", "dq0_sY_per_deg", "dA_sY_per_deg", "dA_sX_per_deg",
                            "dq0_sZ_per_deg", "r2_q0_sY", "r2_A_sY", "r2_A_sX", "r2_q0_sZ"},
                           "S");
    for (int i = 0; i < 3; ++i) {
      nlohmann::json a = nlohmann::json::array(), b = a, c = a;
      std::vector<double> row{double(i)};
      for (int j = 0; j < 4; ++j) {
        a.push_back(sens.S(i, j) * kDegToRad);
        b.push_back(sens.S(i, j));
        c.push_back(sens.fits[j][i].r2);
        row.push_back(sens.S(i, j) * kDegToRad);
      }
      for (int j = 0; j < 4; ++j) row.push_back(sens.fits[j][i].r2);
      scsv.row(row);
      S_deg.push_back(a), S_rad.push_back(b), R2.push_back(c);
      F0.push_back(runs[0].F[i]);
    }
  }
  // Which fits the trim relies on: those whose change over one step of the sweep exceeds the
  // equilibrium tolerance of their output (a flatter one moves nothing the trim measures).
  const double tol[3] = {p.real("tolerance.force") * ref.weight,
                         p.real("tolerance.force") * ref.weight, p.real("tolerance.moment")};
  const double r2_min = p.real("tolerance.r2");
  nlohmann::json relied = nlohmann::json::array();
  std::string weak;
  double worst_r2 = 1;
  for (int i = 0; i < 3; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 4; ++j) {
      const bool used = std::abs(sens.S(i, j)) * step_deg[j] * kDegToRad > tol[i];
      row.push_back(used);
      if (!used) continue;
      worst_r2 = std::min(worst_r2, sens.fits[j][i].r2);
      if (sens.fits[j][i].r2 < r2_min)
        weak += std::string(weak.empty() ? "" : ", ") + rows[i] + "/" + kGaitParamName[j];
    }
    relied.push_back(row);
  }
  const nlohmann::json Sj = {{"rows", {"F_Z", "F_X", "M_Y"}},
                             {"columns", {"q0_sY", "A_sY", "A_sX", "q0_sZ"}},
                             {"units_per_deg", {units[0], units[1], units[2]}},
                             {"S_per_deg", S_deg},
                             {"S_per_rad", S_rad},
                             {"r2", R2},
                             {"relied_on", relied},
                             {"F_base", F0},
                             {"base_gait_deg",
                              {q_base[0] * kRadToDeg, q_base[1] * kRadToDeg, q_base[2] * kRadToDeg,
                               q_base[3] * kRadToDeg}},
                             {"steps_deg", step_deg},
                             {"period", period},
                             {"h_m", base.resolution.h},
                             {"M_Y", "lines' moment + wings' weight about the CoG, nose up > 0"},
                             {"reference",
                              {{"q_Pa", ref.q},
                               {"S_m2", ref.S},
                               {"cbar_m", ref.cbar},
                               {"weight_N", ref.weight},
                               {"body_drag_N", ref.body_drag}}}};
  write_json(ctx.out, "S.json", Sj);

  auto& H = ctx.result.headline;
  H["weight_N"] = ref.weight;
  H["body_drag_N"] = ref.body_drag;
  H["q_Pa"] = ref.q;
  H["S_m2"] = ref.S;
  H["cbar_m"] = ref.cbar;
  H["S_per_deg"] = S_deg;
  H["r2"] = R2;
  H["FZ_base_N"] = runs[0].F[0];
  H["FX_base_N"] = runs[0].F[1];
  H["MY_base_Nm"] = runs[0].F[2];
  H["P_base_W"] = runs[0].P;
  H["runs"] = runs.size();
  H["wall_runs_s"] = wall;
  auto& R = ctx.result;
  for (int i = 0; i < 3; ++i)
    R.add_row(std::string("S row ") + rows[i],
              fmt("%+.4g %+.4g %+.4g %+.4g", S_deg[i][0], S_deg[i][1], S_deg[i][2], S_deg[i][3]),
              std::string(units[i]) + ": q0_sY, A_sY, A_sX, q0_sZ");
  R.add_row("base gait F_Z, F_X, M_Y",
            fmt("%.4g N, %.4g N, %.4g N m (P %.4g W)", runs[0].F[0], runs[0].F[1], runs[0].F[2],
                runs[0].P),
            fmt("weight %.4g N, body drag %.3g N", ref.weight, ref.body_drag, 0, 0));
  R.check("runs completed", true, std::to_string(runs.size()) + " runs");
  R.check("R^2 of the fits the trim relies on", weak.empty(),
          weak.empty() ? fmt("lowest %.4f (>= %.2f)", worst_r2, r2_min, 0, 0)
                       : "below " + std::to_string(r2_min) + ": " + weak);
  // Figure 9's trend: more flapping, more lift (F_Z more negative).
  R.check("dF_Z/dA_sX < 0", sens.S(0, 2) < 0,
          fmt("%.4g N/deg (figure 9: lift grows with A_sX)", sens.S(0, 2) * kDegToRad, 0, 0, 0));
  R.check("circulation solves converged", health.unconverged_steps == 0,
          std::to_string(health.unconverged_steps) + " unconverged steps");
  ctx.result.reference = {{"figure 9", "C_Z falls (more lift) with A_sX; R^2 >= tolerance.r2"}};
}

}  // namespace

FLAPSIM_REGISTER_KIND(ibis_identify, [] {
  scenario::Kind k;
  k.name = "ibis-identify";
  k.summary =
      "Ibis, body fixed: sensitivity matrix S of the period-mean forces to the gait (fig. 9)";
  k.validation = true;
  identify_keys(k.schema);
  k.run = run_ibis_identify;
  // One of its runs (identify.period periods each; the runs go one after the other).
  k.plan = [](const Params& p) { return coupled_plan(p, int(p.integer("identify.period"))); };
  k.plot_scripts = {"plot_control.py"};
  return k;
}());

}  // namespace flapsim::cases
