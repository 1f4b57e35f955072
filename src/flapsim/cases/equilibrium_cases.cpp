// Scenario kind `ibis-equilibrium` (paper section 4.2, figure 7): the body held fixed; for each
// A_sY of a list the other three gait parameters are solved so that the period means vanish:
// lift = weight, line thrust = body drag, M_Y about the CoG (lines + wings' weight) = 0; the
// power at each equilibrium and the minimum-power point.
// Method: the paper's "dedicated controller" inside ONE coupled run (control/trim_controller.hpp):
// after the warm-up periods, each measured period's means correct the gait by a Newton step
// q_free += J_ff^-1 (F_target - F_bar), J from S (equilibrium.S) Broyden-updated; a correction
// is blended in over gait.blend_time (C², bird/gait.hpp) and the settle periods after it are not
// measured, so every measured period is flown at a constant gait. A point is converged when a
// measured period meets the tolerances; the run then moves A_sY to the next value (free
// parameters predicted by J) and the wake carries over. docs/control.md.
// With equilibrium.shoulder = true it solves instead, at the first A_sY and q0_sZ held, F_Z and
// F_X with (q0_sY, A_sX) and reports the shoulder X that cancels M_Y (docs/control.md, "The
// shoulder's position").
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/cases/control_cases.hpp"
#include "flapsim/control/trim_controller.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/scenario/kind.hpp"

namespace flapsim::cases {
namespace {

namespace cp = flapsim::coupling;
namespace fc = flapsim::control;
using scenario::Params;
using scenario::Schema;

// S of the default bird (h = 5 cm, base gait (5, 5, 40, 30) deg, 4th period; ibis-identify's
// S.csv): rows F_Z, F_X, M_Y (N/deg, N/deg, N m/deg), columns q0_sY, A_sY, A_sX, q0_sZ.
const std::vector<double> kDefaultS_per_deg = {-1.0964,  0.15924,   0.016403, 0.15367,    //
                                               -0.14383, -0.017901, 0.10331,  -0.032027,  //
                                               0.069699, -0.029082, 0.039852, -0.081928};

void equilibrium_keys(Schema& s) {
  // The start gait: near the equilibrium at A_sY = 1 deg of the default bird (docs/control.md).
  controlled_bird_keys(s, {2.77, 1, 22.1, 31});
  s.reals("equilibrium.A_sY", std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}, -1, {-90, 90}, "deg",
          "the held A_sY of each equilibrium, in the order flown");
  s.reals("equilibrium.S", kDefaultS_per_deg, 12, {}, "N/deg, N*m/deg",
          "initial Jacobian, rows F_Z, F_X, M_Y, columns q0_sY, A_sY, A_sX, q0_sZ (ibis-identify's "
          "S.csv)");
  s.boolean("equilibrium.broyden", true, "update the Jacobian from the measured periods");
  s.real("equilibrium.max_step", 4.0, Schema::positive(), "deg",
         "largest change of one parameter per correction (trust region)");
  s.integer("equilibrium.warmup_periods", 2, {1, 100},
            "periods before the first measurement (the wake develops)");
  s.integer("equilibrium.settle_periods", 1, {0, 100},
            "unmeasured periods after each gait change (the blend, gait.blend_time, and the "
            "wake's adjustment)");
  s.integer("equilibrium.max_corrections", 8, {1, 100}, "corrections per point before giving up");
  s.integer("equilibrium.confirm_periods", 1, {0, 10},
            "periods a gait within the tolerances is flown again, unchanged, and must stay within "
            "them to count as an equilibrium");
  s.boolean("equilibrium.shoulder", false,
            "solve for the shoulder X instead of q0_sZ (at the first A_sY; docs/control.md)");
  s.real("tolerance.force", 0.01, Schema::positive(), "",
         "|F_Z + W| and |F_X - D_body| <= this x weight");
  s.real("tolerance.moment", 0.01, Schema::positive(), "N*m", "|M_Y| <= this");
}

struct Point {
  double A_sY = 0;  ///< rad
  bool converged = false;
  VecX q, F;  ///< last measured period
  double P = 0, MY_aero = 0, MY_weight = 0;
  int measured = 0, periods = 0;  ///< measured periods, all periods spent on the point
};

/// Vertex of the parabola through three points (x, y); x of the middle one if degenerate.
double parabola_vertex(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
  const double a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
  const double b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
  return a > 0 ? -b / (2 * a) : x1;
}

void run_ibis_equilibrium(const Params& p, scenario::RunContext& ctx) {
  const bool shoulder = p.boolean("equilibrium.shoulder");
  std::vector<double> A_sY;
  for (double a : p.reals("equilibrium.A_sY")) A_sY.push_back(a * kDegToRad);
  if (shoulder) A_sY.resize(1);
  const int warmup = static_cast<int>(p.integer("equilibrium.warmup_periods"));
  const int settle = static_cast<int>(p.integer("equilibrium.settle_periods"));
  const int max_corr = static_cast<int>(p.integer("equilibrium.max_corrections"));
  const int confirm = static_cast<int>(p.integer("equilibrium.confirm_periods"));
  cp::RunSpec spec = controlled_run_spec(p, "ibis-equilibrium");
  spec.model.gait.A_sY = A_sY[0];
  // The budget: every point may use all its corrections.
  spec.periods = warmup + int(A_sY.size()) * ((max_corr + 1) * (settle + 1 + confirm) + settle);
  MatX S(3, 4);
  for (int i = 0; i < 12; ++i) S(i / 4, i % 4) = p.reals("equilibrium.S")[i] * kRadToDeg;
  cp::CoupledRun run(spec, ctx.out, ctx.progress);
  const double f = spec.model.gait.f;
  for (int k = 0; k < warmup; ++k)
    if (!run.run_period()) throw RunError(run.steps_done(), "ibis-equilibrium", "warm-up failed");
  const Reference ref = reference_of(run.result(), p);
  const double tol_F = p.real("tolerance.force") * ref.weight, tol_M = p.real("tolerance.moment");
  // The shoulder mode trims the forces only, with q0_sZ held too: S's F rows and q0_sY, A_sY,
  // A_sX columns (A_sY held).
  const VecX target_full = force_target(ref);
  const int nF = shoulder ? 2 : 3;
  fc::TrimControllerOptions opt;
  opt.tolerance = VecX::Constant(nF, tol_F);
  if (!shoulder) opt.tolerance[2] = tol_M;
  opt.max_step_rad = p.real("equilibrium.max_step") * kDegToRad;
  opt.broyden = p.boolean("equilibrium.broyden");
  opt.broyden_min_rad = 0.05 * kDegToRad;  // below this the secant is mostly period-to-period noise
  fc::TrimController ctl(S.topLeftCorner(nF, nF + 1), 1, target_full.head(nF), opt);
  auto sub = [&](const VecX& v) { return VecX(v.head(nF + 1)); };  // q in the controller's size
  auto full = [&](const VecX& q_sub, const VecX& q) {
    VecX out = q;
    out.head(nF + 1) = q_sub;
    return out;
  };

  io::CsvWriter& csv = ctx.out.timeseries(
      {"period", "point", "measured", "q0_sY_deg", "A_sY_deg", "A_sX_deg", "q0_sZ_deg", "FZ_N",
       "FX_N", "MY_Nm", "MY_aero_Nm", "MY_weight_Nm", "P_W", "res_FZ_N", "res_FX_N", "res_MY_Nm"},
      "equilibrium");
  // Runs one period at the current gait target; writes its row; returns its F.
  VecX q = gait_vector(spec.model.gait);
  auto fly = [&](int point, bool measured) {
    if (!run.run_period())
      throw RunError(run.steps_done(), "ibis-equilibrium",
                     run.result().status_detail.empty() ? "period budget used up"
                                                        : run.result().status_detail);
    const cp::PeriodMean& m = run.last_mean();
    const VecX F = force_vector(m), r = F - target_full;
    csv.row({double(run.periods_done()), double(point), measured ? 1.0 : 0.0, q[0] * kRadToDeg,
             q[1] * kRadToDeg, q[2] * kRadToDeg, q[3] * kRadToDeg, F[0], F[1], F[2], m.MY,
             m.MY_weight, m.P, r[0], r[1], r[2]});
    return F;
  };
  auto set_gait = [&](const VecX& q_new) {
    q = q_new;
    run.set_gait_target(gait_params(q, f));
  };
  std::vector<Point> points;
  for (std::size_t k = 0; k < A_sY.size(); ++k) {
    Point pt;
    pt.A_sY = A_sY[k];
    const int start = run.periods_done();
    if (k > 0) {
      set_gait(full(ctl.move_held(sub(q), A_sY[k]), q));
      for (int s = 0; s < settle; ++s) fly(int(k), false);
    }
    // Measure; a gait within the tolerances is flown `confirm` more periods unchanged, and is
    // an equilibrium when they all are too; otherwise correct, blend in, settle, measure again.
    for (int c = 0, confirmed = 0;;) {
      const VecX F = fly(int(k), true);
      ++pt.measured;
      pt.q = q, pt.F = F;
      const cp::PeriodMean& m = run.last_mean();
      pt.P = m.P, pt.MY_aero = m.MY, pt.MY_weight = m.MY_weight;
      ctl.observe(sub(q), F.head(nF));
      if (ctl.converged(F.head(nF))) {
        if (confirmed++ == confirm) {
          pt.converged = true;
          break;
        }
        continue;
      }
      confirmed = 0;
      if (c++ == max_corr) break;
      set_gait(full(ctl.next(), q));
      for (int s = 0; s < settle; ++s) fly(int(k), false);
    }
    pt.periods = run.periods_done() - start;
    points.push_back(pt);
  }
  const cp::RunResult res = run.finish();

  // Results: the equilibria, the minimum of power, the shoulder.
  nlohmann::json eq = nlohmann::json::array();
  int best = -1;
  bool all = true;
  double worst_F = 0, worst_M = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Point& pt = points[k];
    const VecX r = pt.F - target_full;
    all = all && pt.converged;
    worst_F = std::max({worst_F, std::abs(r[0]), std::abs(r[1])});
    if (!shoulder) worst_M = std::max(worst_M, std::abs(r[2]));
    if (pt.converged && (best < 0 || pt.P < points[best].P)) best = int(k);
    eq.push_back({{"A_sY_deg", pt.A_sY * kRadToDeg},
                  {"converged", pt.converged},
                  {"q0_sY_deg", pt.q[0] * kRadToDeg},
                  {"A_sX_deg", pt.q[2] * kRadToDeg},
                  {"q0_sZ_deg", pt.q[3] * kRadToDeg},
                  {"P_W", pt.P},
                  {"FZ_N", pt.F[0]},
                  {"FX_N", pt.F[1]},
                  {"MY_Nm", pt.F[2]},
                  {"MY_aero_Nm", pt.MY_aero},
                  {"MY_weight_Nm", pt.MY_weight},
                  {"residual_FZ_N", r[0]},
                  {"residual_FX_N", r[1]},
                  {"residual_MY_Nm", r[2]},
                  {"measured_periods", pt.measured},
                  {"periods", pt.periods}});
  }
  auto& H = ctx.result.headline;
  auto& R = ctx.result;
  H["weight_N"] = ref.weight;
  H["body_drag_N"] = ref.body_drag;
  H["equilibria"] = eq;
  H["periods"] = res.periods.size();
  H["wall_s"] = res.wall_s;
  H["jacobian_final_per_deg"] = nlohmann::json::array();
  for (int i = 0; i < ctl.jacobian().rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < ctl.jacobian().cols(); ++j) row.push_back(ctl.jacobian()(i, j) * kDegToRad);
    H["jacobian_final_per_deg"].push_back(row);
  }
  H["broyden_updates"] = ctl.broyden_updates();
  nlohmann::json J = {{"equilibria", eq},
                      {"weight_N", ref.weight},
                      {"body_drag_N", ref.body_drag},
                      {"h_m", spec.resolution.h},
                      {"shoulder_mode", shoulder}};
  for (const Point& pt : points)
    R.add_row(
        fmt("A_sY = %.3g deg", pt.A_sY * kRadToDeg),
        fmt("q0_sY %.3g, A_sX %.3g, q0_sZ %.3g deg", pt.q[0] * kRadToDeg, pt.q[2] * kRadToDeg,
            pt.q[3] * kRadToDeg),
        fmt("P %.4g W, %g periods", pt.P, pt.periods) + (pt.converged ? "" : ", NOT converged"));
  R.check("every point converged", all,
          fmt("largest residual: force %.3g N (<= %.3g), moment %.3g N m (<= %.3g)", worst_F, tol_F,
              worst_M, tol_M));
  if (shoulder) {
    // Moving the wings forward by dx moves the lines' moment by -dx F_Z and the wings' weight's
    // by -dx m_w g (forces unchanged, the body being held): dx = -M_Y / (-F_Z - m_w g).
    const Point& pt = points[0];
    const double W_wings = ref.weight - p.real("body.mass") * p.real("gravity");
    const double dx = -pt.F[2] / (-pt.F[0] - W_wings);
    const double x = p.reals("body.shoulder")[0] + dx;
    H["shoulder_x_for_zero_MY_m"] = x;
    H["shoulder_dx_m"] = dx;
    J["shoulder_x_for_zero_MY_m"] = x;
    R.add_row("shoulder X for M_Y = 0", x, "m", fmt("%+.4g m from body.shoulder", dx));
  } else if (best >= 0) {
    const Point& b = points[best];
    double vertex = b.A_sY;
    const bool inside = best > 0 && best + 1 < int(points.size()) && points[best - 1].converged &&
                        points[best + 1].converged;
    if (inside)
      vertex = parabola_vertex(points[best - 1].A_sY, points[best - 1].P, b.A_sY, b.P,
                               points[best + 1].A_sY, points[best + 1].P);
    H["minimum_power"] = {{"A_sY_deg", b.A_sY * kRadToDeg},
                          {"P_W", b.P},
                          {"inside_range", inside},
                          {"parabola_vertex_A_sY_deg", vertex * kRadToDeg}};
    J["minimum_power"] = H["minimum_power"];
    R.add_row("minimum power", b.P, "W",
              fmt("at A_sY = %.3g deg (parabola vertex %.3g deg)", b.A_sY * kRadToDeg,
                  vertex * kRadToDeg));
    if (points.size() >= 3)  // a minimum inside needs three points at least
      R.check("minimum of power inside the range", inside,
              inside ? "" : "at an end of the A_sY list: the power still falls beyond it");
  }
  write_json(ctx.out, "equilibrium.json", J);
  ctx.result.reference = {
      {"figure 7", "minimum power at A_sY ~ 5 deg (the paper's 33.8 W at 15 m/s)"},
      {"tolerance", "force <= tolerance.force x weight, |M_Y| <= tolerance.moment"}};
}

}  // namespace

FLAPSIM_REGISTER_KIND(ibis_equilibrium, [] {
  scenario::Kind k;
  k.name = "ibis-equilibrium";
  k.summary = "Ibis, body fixed: zero-mean-force gaits over A_sY and their power (fig. 7)";
  k.validation = true;
  equilibrium_keys(k.schema);
  k.run = run_ibis_equilibrium;
  // The grid and memory of its one run; its length depends on how fast each point converges
  // (steps: one period).
  k.plan = [](const Params& p) { return coupled_plan(p, 1); };
  k.plot_scripts = {"plot_control.py"};
  return k;
}());

}  // namespace flapsim::cases
