// The controlled free flight of the bird kinds (`ibis-trim`, `ibis-speed-step`, `power-table`;
// paper sections 4.3, 5): a coupled run (coupling/run.hpp) whose body is first held and then
// freed in X, Z and pitch, with the closed loop of figure 10 (control/longitudinal.hpp) closed
// once per flapping period:
//   held      the body's coordinates move as FlightPlan::hold says (locked, or X at a
//             prescribed speed) for hold_periods periods, the wake developing; with hold_trim
//             the fixed-body trim controller (control/trim_controller.hpp) corrects the gait
//             after each of these periods from the second on, so that the bird is released on
//             a zero-mean-force gait (section 5.1);
//   free      X, Z and pitch fly (y, yaw, roll stay locked); after each period the PI loops on
//             v_Z, v_X and the PID on theta read the period means of the last period (eq. 7),
//             the force demand is allocated to the gait by S+ with eq. 11's pitch subtraction,
//             q = q_eq + S+ dF - theta_bar e_q0_sY, and the new gait is blended in (C², bird/
//             gait.hpp).
// q_eq, the linearisation point, is the gait at the release. The gains are the paper's pole
// placement (eq. 14-16) for the bird's mass and its pitch inertia about the CG at the release.
// Frames: D (= I), X forward, Z down (v_Z > 0 sinking), pitch nose up > 0.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "flapsim/cases/control_cases.hpp"
#include "flapsim/control/longitudinal.hpp"
#include "flapsim/scenario/kind.hpp"

namespace flapsim::coupling {
class Archive;
}

namespace flapsim::cases {

/// The keys of the free-flight kinds (besides the bird's groups): the controller (S, poles),
/// the hold and the diagnostics. gait_deg: the start gait (the fixed-body equilibrium).
void flight_keys(scenario::Schema& s, const std::array<double, 4>& gait_deg, int hold_periods);

struct FlightPlan {
  int hold_periods = 4;
  coupling::BodyMotion hold;  ///< the body during the hold (all locked by default)
  bool hold_trim = true;
  int periods = 0;  ///< all periods of the run, hold included
  /// The references of the loops at time t (s): v_Z, v_X (m/s, frame D) and theta (rad).
  std::function<control::LongitudinalState(double t_s)> reference;
  std::string series = "flight";  ///< name of the per-period CSV
};

/// One flapping period of a flight (the row of flight.csv).
struct FlightPeriod {
  int period = 0;     ///< 1-based
  double t_end = 0;   ///< s, end of the period
  bool free = false;  ///< flown with the body free
  VecX q;             ///< gait target flown (rad): [q0_sY, A_sY, A_sX, q0_sZ]
  coupling::PeriodMean mean;
  control::LongitudinalState ref;  ///< the references at the end of the period
  Vec3 dF = Vec3::Zero();          ///< the loops' force demand after it (N, N, N m)
  /// Instantaneous extremes over the period: |v_Z| of the CG (m/s), the pitch (rad).
  double vZ_abs_max = 0, pitch_min = 0, pitch_max = 0;
};

/// A period's row in a checkpoint (coupling/checkpoint.hpp).
void visit(coupling::Archive& a, FlightPeriod& fp);

struct FlightResult {
  std::vector<FlightPeriod> periods;
  coupling::RunResult run;
  Reference ref;
  control::LongitudinalModel model;
  double inertia_Y = 0;                   ///< kg m^2, the bird's about its CG at the release
  int release_period = 0;                 ///< periods flown before the release
  std::array<int, 3> grid_shift_cells{};  ///< how far the grid followed the bird
};

/// The run spec of a free flight: the bird's groups, the grid following the bird, the diagnostics
/// and output of the keys, plan.periods long.
coupling::RunSpec flight_run_spec(const scenario::Params& p, const std::string& label, int periods);

/// Flies the plan (writes flight.csv, one row per period) and returns what it measured. Throws
/// RunError (the run fails, naming the step and period) if the bird leaves the grid or tumbles:
/// a flight the loops did not hold has no result.
/// Checkpoints (spec.output.checkpoint_every, coupling::CoupledRun): each one also holds the
/// loops' state between steps (CoupledRun::checkpoint_with): the period being flown and its
/// row so far, the gait target, the hold's trim controller and the loops' integrators, the
/// running mean of the every-step loops, the soft release's dampers, the periods flown and the
/// controller's model; the body's motion (held, which coordinates are free), its dampers and
/// the grid's offset are the bird's (CoupledBird::save). A resumed flight continues from the
/// step its checkpoint followed, as the flight that was not stopped did.
FlightResult fly(const scenario::Params& p, const coupling::RunSpec& spec, const FlightPlan& plan,
                 scenario::RunContext& ctx);

/// True when the flight flew all plan.periods periods (no tumble, never left the grid).
bool flew_all(const FlightResult& f, const FlightPlan& plan);
/// Records the periods flown and how far the grid followed the bird; returns flew_all.
bool report_flown(const FlightResult& f, const FlightPlan& plan, scenario::RunContext& ctx);

/// Means of the n free periods ending with period `last` (1-based; 0: the last flown).
coupling::PeriodMean mean_of_last(const FlightResult& f, int n, int last = 0);

/// The summary's common parts of a flight: the controller, the reference quantities, the last
/// period's means and the solver health.
void report_flight(const FlightResult& f, scenario::RunContext& ctx);

}  // namespace flapsim::cases
