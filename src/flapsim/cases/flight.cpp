#include "flapsim/cases/flight.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "flapsim/control/period_average.hpp"
#include "flapsim/control/trim_controller.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/coupling/checkpoint.hpp"
#include "flapsim/io/output.hpp"

namespace flapsim::cases {

namespace cp = flapsim::coupling;
namespace fc = flapsim::control;
namespace mb = flapsim::multibody;
using scenario::Params;
using scenario::Schema;

namespace {

// S of the default bird without the section moment (the free-flight kinds' lines, below)
// around its fixed-body equilibrium at A_sY = 4 deg (h = 5 cm, gait (4.15, 4, 28.1, 38.4) deg,
// 4th period; ibis-identify's S.csv there, docs/control.md "Pitch"): rows F_Z, F_X, M_Y
// (N/deg, N/deg, N m/deg), columns q0_sY, A_sY, A_sX, q0_sZ.
const std::vector<double> kFlightS_per_deg = {-1.2927,   -0.0089551, -0.065979, 0.29556,    //
                                              -0.12368,  -0.046539,  0.06773,   -0.012474,  //
                                              0.0066582, -0.015197,  0.031847,  -0.062227};

/// The bird's moment of inertia (kg m^2) about the Y axis through its CG, kinematics d.
double pitch_inertia(const cp::CoupledBird& b, const mb::Data& d) {
  const mb::Model& m = b.bird().model;
  Vec3 x, v;
  b.bird_cg(d, x, v);
  double I = 0;
  for (int f = 0; f < int(m.frames.size()); ++f) {
    const double mf = m.frames[f].mass;
    if (mf <= 0) continue;
    const Vec3 r = d.c_I[f] - x;
    I += d.Ic_I[f](1, 1) + mf * (r.x() * r.x() + r.z() * r.z());
  }
  return I;
}

std::vector<std::string> flight_columns() {
  return {"period",        "t_end_s",       "free",   "q0_sY_deg", "A_sY_deg",  "A_sX_deg",
          "q0_sZ_deg",     "FZ_N",          "FX_N",   "MY_Nm",     "FX_body_N", "P_W",
          "P_aero_W",      "P_dampers_W",   "vX_m_s", "vZ_m_s",    "theta_deg", "ref_vX_m_s",
          "ref_vZ_m_s",    "ref_theta_deg", "dFZ_N",  "dFX_N",     "dMY_Nm",    "vZ_abs_max_m_s",
          "pitch_min_deg", "pitch_max_deg"};
}

}  // namespace

void flight_keys(Schema& s, const std::array<double, 4>& gait_deg, int hold_periods) {
  controlled_bird_keys(s, gait_deg);
  // The paper's free flight (figure 10, docs/control.md "Pitch"): the lines transfer forces
  // only (section 2.3; with the airfoil's nose-down section moment the trimmed bird is 8 times
  // more unstable in pitch than any period-mean loop can hold), and the loops act after every
  // step on the running mean of eq. 7, each change blended in over a quarter period: the
  // delays of the loop (half a period in the mean, half the blend) are what limit it.
  s.set_default("polar.section_moment", false);
  s.set_default("gait.blend_time", 0.0625);
  wake_keys(s);
  // Several periods of wake behind the bird: figure 13's tip-vortex rise over a low-lift phase
  // shows a period or more behind the wings.
  s.set_default("wake.periods", 2.0);
  s.integer("output.field_phases", 4, {0, 1000},
            "wake fields and the bird's VTK at t/T = k / field_phases of the last period "
            "(figure 11; 0: none)");
  s.integer("output.snapshots", 8, {1, 1000}, "wing snapshots over the last period");
  s.reals("control.S", kFlightS_per_deg, 12, {}, "N/deg, N*m/deg",
          "sensitivity matrix of the loops' allocation (eq. 8, 11), rows F_Z, F_X, M_Y, columns "
          "q0_sY, A_sY, A_sX, q0_sZ (ibis-identify's S.csv around the start gait)");
  s.real("control.a_translation", 0.8, Schema::positive(), "1/s",
         "double pole of the v_X and v_Z loops (eq. 15; the paper's 1/(5T))");
  s.real("control.vz_damping", 0.0, {0, 100}, "N s/m",
         "sink-rate damping -dF_Z/dv_Z given to the v_Z loop's pole placement (0: the paper's "
         "integrator plant, eq. 14-15; docs/control.md \"Speed step\")");
  s.real("control.a_pitch", 1.3, Schema::positive(), "1/s",
         "triple pole of the pitch loop (eq. 16; the paper's 1/(3T))");
  s.real("control.theta_ref", 0.0, {-45, 45}, "deg", "pitch reference (nose up > 0)");
  s.integer("control.hold_periods", hold_periods, {1, 1000},
            "periods with the body held before X, Z and pitch are freed (the wake develops)");
  s.boolean("control.hold_trim", true,
            "correct the gait during the hold with the fixed-body trim controller (zero mean "
            "force at the release; ibis-equilibrium's method)");
  s.real("control.hold_max_step", 2.0, Schema::positive(), "deg",
         "largest change of one gait parameter per correction during the hold");
  s.string("control.update", std::string("step"), {"period", "step"},
           "when the loops act: after each period on its means (period), or after every flow "
           "step on the running mean over the last period, eq. 7 at every t (step; each new "
           "gait target then blends in over gait.blend_time, C²)");
  s.string("control.allocate", std::string("all"), {"all", "hold-A_sY"},
           "gait parameters the loops move: all four by S+ (eq. 11, the paper's), or "
           "q0_sY, A_sX, q0_sZ with A_sY held (S restricted to those columns: square, inverted)");
  s.string("control.free", std::string("x-z-pitch"), {"x-z-pitch", "x-z", "pitch"},
           "body coordinates freed at the release, the others stay locked (x-z-pitch: the "
           "paper's; docs/control.md \"Pitch\" for what holding the pitch needs)");
  s.boolean("control.pitch_compensation", true,
            "eq. 11: subtract the period-mean pitch from q0_sY (false: the pitch's effect on the "
            "wings is left to the loops)");
  s.boolean("control.loops", true,
            "close the loops after the release (false: the gait stays that of the release, "
            "the open-loop response)");
  s.integer("control.release_periods", 4, {0, 1000},
            "soft release: dampers on X, Z and pitch faded to zero over these periods (0: none)");
  s.real("control.release_tau", 0.05, Schema::positive(), "s",
         "soft release: the dampers' time constant at the release (m/C, I_Y/C)");
  checkpoint_key(s);
}

cp::RunSpec flight_run_spec(const Params& p, const std::string& label, int periods) {
  cp::RunSpec s = controlled_run_spec(p, label);
  s.periods = periods;
  s.model.follow_body = true;  // the grid re-centred on the bird (whole cells)
  s.diagnostics = diagnostics_from(p);
  s.output.full = true;
  s.output.field_phases = static_cast<int>(p.integer("output.field_phases"));
  s.output.snapshots = static_cast<int>(p.integer("output.snapshots"));
  s.output.vtk_every = 0;  // the bird's VTK at the field phases only
  s.output.field_every = 0;
  s.output.checkpoint_every = static_cast<int>(p.integer("output.checkpoint_every"));
  return s;
}

namespace {

void visit(cp::Archive& a, Reference& r) { a(r.q), a(r.S), a(r.cbar), a(r.weight), a(r.body_drag); }

}  // namespace

void visit(cp::Archive& a, FlightPeriod& fp) {
  a(fp.period), a(fp.t_end), a(fp.free), a(fp.q);
  cp::visit(a, fp.mean);
  cp::visit(a, fp.ref);
  a(fp.dF), a(fp.vZ_abs_max), a(fp.pitch_min), a(fp.pitch_max);
}

FlightResult fly(const Params& p, const cp::RunSpec& spec, const FlightPlan& plan,
                 scenario::RunContext& ctx) {
  FlightResult out;
  cp::CoupledRun run(spec, ctx.out, ctx.progress);
  cp::CoupledBird& bird = run.bird();
  if (!run.resumed()) bird.set_body_motion(plan.hold);
  const double T = run.period(), f = spec.model.gait.f, dt = bird.options().dt;  // s, Hz, s
  MatX S(3, 4);
  for (int i = 0; i < 12; ++i) S(i / 4, i % 4) = p.reals("control.S")[i] * kRadToDeg;
  VecX q = gait_vector(spec.model.gait);
  io::CsvWriter& csv = ctx.out.timeseries(flight_columns(), plan.series);
  std::unique_ptr<fc::TrimController> trim;
  std::unique_ptr<fc::LongitudinalController> ctl;
  auto make_trim = [&] {  // the hold's corrections (from the second period on)
    fc::TrimControllerOptions o;
    o.tolerance = VecX(3);
    o.tolerance << 0.01 * out.ref.weight, 0.01 * out.ref.weight, 0.01;
    o.max_step_rad = p.real("control.hold_max_step") * kDegToRad;
    o.broyden = false;
    trim = std::make_unique<fc::TrimController>(S, 1, force_target(out.ref), o);
  };
  // The soft release: damping constants of X and Z (N s/m; x), of the pitch (N m s/rad; z).
  Vec3 release_C = Vec3::Zero();
  double t_release = 0;
  std::array<double, 6> release_rate{};  // the body's rates at the release (m/s, rad/s)
  const int n_release = static_cast<int>(p.integer("control.release_periods"));
  // Every-step loops: the running mean of eq. 7 of (v_Z, v_X, theta), held over each step.
  const bool every_step = p.string("control.update") == "step" && p.boolean("control.loops");
  fc::PeriodAverage running(T);
  VecX state(3);
  int k = 1;  // the period being flown (1-based)
  FlightPeriod fp;
  auto begin_period = [&] {
    fp = FlightPeriod{};
    fp.period = k;
    fp.free = k > plan.hold_periods;
    fp.q = q;
    fp.pitch_min = 1e300, fp.pitch_max = -1e300;
  };
  // What the loops carry from one step to the next (the checkpoint's run/driver): everything
  // above that changes, the controllers' states, and the periods flown.
  auto visit_loop = [&](cp::Archive& a) {
    a(k), visit(a, fp), a(q);
    bool has_trim = trim != nullptr, has_ctl = ctl != nullptr;
    fc::TrimController::State ts = trim ? trim->state() : fc::TrimController::State{};
    fc::LongitudinalController::State cs = ctl ? ctl->state() : fc::LongitudinalController::State{};
    a(has_trim), a(has_ctl);
    if (has_trim) cp::visit(a, ts);
    if (has_ctl) cp::visit(a, cs);
    a(release_C), a(t_release), a(release_rate);
    cp::visit(a, running);
    a.list(out.periods);
    visit(a, out.ref);
    cp::visit(a, out.model);
    a(out.inertia_Y), a(out.release_period);
    if (!a.reading()) return;
    const std::string where = ctx.out.path(cp::checkpoint_file(spec.output.series));
    try {
      if (has_trim) make_trim(), trim->restore(ts);
    } catch (const std::invalid_argument&) {
      throw InputError(where, "checkpoint: a trim controller of other sizes");
    }
    if (has_ctl) {
      if (out.model.S.rows() != 3 || out.model.S_pinv.cols() != 3 || out.model.q_eq.size() != 4)
        throw InputError(where, "checkpoint: a flight controller of other sizes");
      ctl = std::make_unique<fc::LongitudinalController>(out.model);
      ctl->restore(cs);
    }
  };
  // A resumed flight continues from the step its checkpoint followed, whose report it has not
  // handled yet.
  bool pending = run.checkpoint_with(visit_loop);
  if (!pending) begin_period();
  while (k <= plan.periods) {
    if (!pending) {
      if (release_C.x() > 0) {  // the soft release, faded linearly in time
        const double w = std::max(0.0, 1.0 - (bird.state().t - t_release) / (n_release * T));
        bird.set_body_damping({w * release_C.x(), 0, w * release_C.x(), 0, w * release_C.z(), 0},
                              release_rate);
      }
      if (!run.step()) break;
    }
    pending = false;
    const cp::StepReport& r = bird.report();
    state << r.v_cg.z(), r.v_cg.x(), r.pitch;
    running.push_held(r.t, r.t + dt, state);
    if (every_step && ctl) {
      const VecX m = running.mean();
      const double t1 = r.t + dt;
      q = ctl->update(plan.reference(t1), {m[0], m[1], m[2]}, dt);
      run.set_gait_target(gait_params(q, f));
    }
    fp.vZ_abs_max = std::max(fp.vZ_abs_max, std::abs(r.v_cg.z()));
    fp.pitch_min = std::min(fp.pitch_min, r.pitch), fp.pitch_max = std::max(fp.pitch_max, r.pitch);
    if (run.steps_done() % run.steps_per_period() != 0) continue;
    // The end of period k.
    fp.t_end = k * T;
    fp.mean = run.last_mean();
    fp.ref = plan.reference(fp.t_end);
    if (k == 1) out.ref = reference_of(run.result(), p);
    if (!fp.free) {
      // The hold: fixed-body Newton corrections of the gait towards zero mean force (the blend
      // of a correction overlaps the next period: no Broyden update from such periods).
      if (plan.hold_trim && k >= 2) {
        if (!trim) make_trim();
        const VecX F = force_vector(fp.mean);
        if (!trim->converged(F)) {
          q = trim->correct(q, F);
          run.set_gait_target(gait_params(q, f));
        }
      }
      if (k == plan.hold_periods) {  // the release: X, Z and pitch fly from here on
        out.release_period = k;
        out.inertia_Y = pitch_inertia(bird, bird.data_at_lines());
        // With A_sY held its column of S is zero: S+ then has a zero row for it and inverts
        // the other three columns.
        MatX S_alloc = S;
        if (p.string("control.allocate") == "hold-A_sY") S_alloc.col(1).setZero();
        out.model = fc::longitudinal_model(S_alloc, q, run.result().mass, out.inertia_Y,
                                           p.real("control.a_translation"),
                                           p.real("control.a_pitch"), p.real("control.vz_damping"));
        out.model.compensate_pitch = p.boolean("control.pitch_compensation");
        ctl = std::make_unique<fc::LongitudinalController>(out.model);
        cp::BodyMotion m = plan.hold;
        const std::string& which = p.string("control.free");
        if (which != "pitch") m.role[bird::kBodyX] = m.role[bird::kBodyZ] = multibody::Role::Free;
        if (which != "x-z") m.role[bird::kBodyPitch] = multibody::Role::Free;
        bird.set_body_motion(m);
        t_release = bird.state().t;
        for (int c = 0; c < 6; ++c) release_rate[c] = bird.state().qd[bird.bird().body_coord[c]];
        const double tau = p.real("control.release_tau");
        if (n_release > 0) release_C = Vec3(run.result().mass / tau, 0, out.inertia_Y / tau);
      }
    } else {
      // Figure 10's loop on the last period's means (eq. 7), allocated by eq. 11.
      const control::LongitudinalState measured{fp.mean.vZ, fp.mean.vX, fp.mean.theta};
      if (every_step) {
        fp.dF = ctl->force_demand();
      } else if (p.boolean("control.loops")) {
        q = ctl->update(fp.ref, measured, T);
        fp.dF = ctl->force_demand();
        run.set_gait_target(gait_params(q, f));
      }
    }
    const cp::PeriodMean& m = fp.mean;
    const VecX F = force_vector(m);
    csv.row({double(k),
             fp.t_end,
             fp.free ? 1.0 : 0.0,
             fp.q[0] * kRadToDeg,
             fp.q[1] * kRadToDeg,
             fp.q[2] * kRadToDeg,
             fp.q[3] * kRadToDeg,
             F[0],
             F[1],
             F[2],
             m.FX_body,
             m.P,
             m.P_aero,
             m.P_dampers,
             m.vX,
             m.vZ,
             m.theta * kRadToDeg,
             fp.ref.v_x,
             fp.ref.v_z,
             fp.ref.theta * kRadToDeg,
             fp.dF[0],
             fp.dF[1],
             fp.dF[2],
             fp.vZ_abs_max,
             fp.pitch_min * kRadToDeg,
             fp.pitch_max * kRadToDeg});
    out.periods.push_back(fp);
    ++k;
    begin_period();
  }
  // A bird the loops did not hold is a failed run, not a result (its periods stay in the CSV).
  if (run.result().status != cp::Status::ok) {
    const int kf = int(out.periods.size()) + 1;
    throw RunError(run.steps_done(), "free flight",
                   run.result().status_detail + " in period " + std::to_string(kf) +
                       (kf > plan.hold_periods ? " (free)" : " (held)") +
                       ": the loops did not hold the bird; " + plan.series +
                       ".csv has the periods flown");
  }
  out.grid_shift_cells = bird.grid_shift_cells();
  out.run = run.finish();
  return out;
}

bool flew_all(const FlightResult& f, const FlightPlan& plan) {
  return f.run.status == cp::Status::ok && int(f.periods.size()) == plan.periods;
}

bool report_flown(const FlightResult& f, const FlightPlan& plan, scenario::RunContext& ctx) {
  // (fly() fails the run if the bird left the domain or tumbled: here it flew)
  const bool flew = flew_all(f, plan);
  ctx.result.add_row("periods flown, grid moved",
                     fmt("%g, %g, %g cells (X, Z)", double(f.periods.size()), f.grid_shift_cells[0],
                         f.grid_shift_cells[2]),
                     "the grid follows the bird");
  return flew;
}

cp::PeriodMean mean_of_last(const FlightResult& f, int n, int last) {
  cp::PeriodMean s;
  int c = 0;
  const int end = last > 0 ? std::min<int>(last, int(f.periods.size())) : int(f.periods.size());
  for (int k = end - 1; k >= 0 && c < n && f.periods[k].free; --k, ++c) {
    const cp::PeriodMean& m = f.periods[k].mean;
    s.FX += m.FX, s.FZ += m.FZ, s.MY += m.MY, s.P += m.P, s.MY_weight += m.MY_weight;
    s.P_aero += m.P_aero, s.P_dampers += m.P_dampers, s.FX_body += m.FX_body;
    s.vX += m.vX, s.vZ += m.vZ, s.theta += m.theta;
  }
  if (c == 0) return s;
  for (double* x : {&s.FX, &s.FZ, &s.MY, &s.P, &s.MY_weight, &s.P_aero, &s.P_dampers, &s.FX_body,
                    &s.vX, &s.vZ, &s.theta})
    *x /= c;
  return s;
}

void report_flight(const FlightResult& f, scenario::RunContext& ctx) {
  auto& H = ctx.result.headline;
  const fc::LongitudinalModel& m = f.model;
  H["weight_N"] = f.ref.weight;
  H["body_drag_N"] = f.ref.body_drag;
  H["mass_kg"] = f.run.mass;
  H["inertia_Y_kg_m2"] = f.inertia_Y;
  H["release_period"] = f.release_period;
  H["periods"] = f.periods.size();
  H["status"] = f.run.status == cp::Status::ok ? "ok" : f.run.status_detail;
  H["gains"] = {{"vz", {{"kp", m.z.kp}, {"ki", m.z.ki}}},
                {"vx", {{"kp", m.x.kp}, {"ki", m.x.ki}}},
                {"theta", {{"kp", m.theta.kp}, {"ki", m.theta.ki}, {"kd", m.theta.kd}}}};
  if (m.q_eq.size() == 4)
    H["q_eq_deg"] = {m.q_eq[0] * kRadToDeg, m.q_eq[1] * kRadToDeg, m.q_eq[2] * kRadToDeg,
                     m.q_eq[3] * kRadToDeg};
  H["wall_s"] = f.run.wall_s;
  H["wall_per_period_s"] = f.run.wall_s / std::max<std::size_t>(1, f.periods.size());
  H["grid_shift_cells"] = f.grid_shift_cells;
  if (f.run.checkpoints > 0)  // written by this process (a resumed run: since its resumption)
    H["checkpoint"] = {{"written", f.run.checkpoints},
                       {"bytes", f.run.checkpoint_bytes},
                       {"write_s_total", f.run.checkpoint_s}};
  auto& R = ctx.result;
  R.add_row("bird mass, pitch inertia", fmt("%.4g kg, %.4g kg m^2", f.run.mass, f.inertia_Y),
            "inertia about the CG at the release");
  R.add_row("gains v_X (k_P, k_I)", fmt("%.4g N s/m, %.4g N/m", m.x.kp, m.x.ki), "eq. 15");
  R.add_row("gains v_Z (k_P, k_I)", fmt("%.4g N s/m, %.4g N/m", m.z.kp, m.z.ki),
            m.z.kp == m.x.kp && m.z.ki == m.x.ki ? "eq. 15" : "eq. 15 with control.vz_damping");
  R.add_row(
      "gains theta (k_P, k_I, k_D)",
      fmt("%.4g N m/rad, %.4g N m/(rad s), %.4g N m s/rad", m.theta.kp, m.theta.ki, m.theta.kd),
      "eq. 16");
  R.check("circulation solves converged", f.run.health.unconverged_steps == 0,
          std::to_string(f.run.health.unconverged_steps) + " unconverged steps");
}

}  // namespace flapsim::cases
