// The coupled run: a CoupledBird (step.hpp) flown for a whole number of flapping periods in a
// VPM domain sized for it, with the period means of eq. 7 and the diagnostics of section 5.1.
//
// run_coupled(spec) builds the model from the spec (resolution.hpp: the one grid spacing h sets
// the flow grid, the line's shedding spacing, its core and the particle volume; dt from the CFL;
// the domain from the bird's extent and the wake to keep), advances it step by step and, through
// the hooks of the spec, measures as it goes:
//   - period means (control::PeriodAverage, eq. 7) of F_X, F_Z, M_Y and the power, one per
//     period;
//   - the control-volume force of eq. 17 on boxes around the bird (control_volume.hpp), a
//     diagnostic that changes nothing in the run;
//   - the frozen wake of figure 12 (wake/frozen_wake.hpp);
//   - outputs at their cadence: timeseries.csv (one row per step), the lines, skeleton and
//     feathers as VTK poly data, the wake as VTK image data, the per-point table of the last
//     period and wing snapshots (run_output.hpp).
// It returns a RunResult: what a scenario kind needs to report and check the run.
//
// Several birds (spec.birds, formation.hpp): each its own CoupledBird on the one flow, the
// domain grown to hold them all (holding_birds); the first bird is "the bird" of everything
// above (the result's periods, the last period, line_points.csv, the diagnostics), and every
// bird has its FormationRecord, its time series (timeseries_<name>.csv for the others) and its
// VTK lines, skeleton and feathers (lines_<name>, ...).
//
// Time and phase: t = 0 is mid-downstroke of the gait (t/T = 0 mod 1). Step n solves the lines
// at t_n = n dt; its loads hold over [t_n, t_{n+1}] (step.hpp), so a period's mean is the mean
// of its spp steps' values. Frames: D = I (step.hpp), Z down: lift = -F_Z, thrust = +F_X; M_Y is
// about the body's centre of gravity, nose up positive.
#pragma once

#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/control/period_average.hpp"
#include "flapsim/coupling/formation.hpp"
#include "flapsim/coupling/resolution.hpp"
#include "flapsim/coupling/step.hpp"
#include "flapsim/wake/control_volume.hpp"

namespace flapsim::io {
class Output;
class Progress;
class CsvWriter;
class CheckpointReader;
}  // namespace flapsim::io
namespace flapsim::wake {
class FrozenWake;
}

namespace flapsim::coupling {

/// The diagnostics a run computes besides the bird's own forces.
struct DiagnosticsSpec {
  /// Control-volume force (eq. 17) on these boxes (m, frame D; empty: none). The first box is
  /// the reported one; a second one with another back face shows the box does not matter.
  std::vector<wake::Box> cv_boxes;
  bool cv_curl_u = true;     ///< omega = curl u in eq. 17 (false: the particles' omega)
  std::string cv_where;      ///< scenario key named in errors about the boxes
  bool frozen_wake = false;  ///< assemble the frozen wake (figure 12) and write it at the end
  double frozen_x = -0.65;   ///< m, X of the near-wake slab whose snapshots are laid out
};

/// What a run writes (all into the io::Output it is given).
struct OutputSpec {
  std::string series = "timeseries";  ///< name of the per-step CSV
  bool full = true;                   ///< also VTK, wake fields, line_points.csv and wing snapshots
  int vtk_every = 4;                  ///< steps between line/skeleton/feathers VTK (0: none)
  int field_every = 21;               ///< steps between wake .vti (0: none)
  int snapshots = 8;                  ///< wing snapshots over the last period
  /// > 0: the wake fields and the bird's VTK only at t/T = k / field_phases (k = 0 ..
  /// field_phases, the nearest steps) of the last period, instead of every field_every and
  /// vtk_every steps (figure 11's instants of a long run).
  int field_phases = 0;
  /// > 0: a checkpoint every this many periods (and at the end of the last one), from which
  /// `flapsim run --resume` continues the run bit-identically (CoupledRun, "Checkpoint").
  int checkpoint_every = 0;
};

struct RunSpec {
  CouplingOptions model;  ///< the physics; grid, dt, line spacing are set from resolution
  Resolution resolution;
  Domain domain;
  int periods = 5;
  DiagnosticsSpec diagnostics;
  OutputSpec output;
  std::string label = "ibis-fixed";  ///< shown on the progress line
  /// A formation (formation.hpp): the birds, each placed relative to model's (empty: the one
  /// bird of model). With several birds the control volume and checkpoints are refused (they
  /// are one bird's). The domain is grown to hold all of them (holding_birds).
  std::vector<FormationBird> birds;
  /// >= 0: only birds[alone] flies, in the domain sized for all the birds (its solo reference).
  int alone = -1;
};

/// Eq. 7 over one flapping period (the loads held over each step).
struct PeriodMean {
  double FX = 0, FZ = 0;  ///< N, lifting lines, frame I
  double MY = 0;          ///< N m, about the CoG
  double P = 0;           ///< W, both wings' joints
  double MY_weight = 0;   ///< N m, the wings' weight about the CoG (StepReport)
  double P_aero = 0;      ///< W, the lines' work on the air
  double P_dampers = 0;   ///< W, dissipated by the feather dampers
  double FX_body = 0;     ///< N, the body drag's X component (eq. 5; < 0)
  /// The flight state: the whole bird's CG velocity (m/s, frame D; v_Z > 0 sinking) and the
  /// body's pitch (rad, nose up > 0); the means of their values at the steps' line solves.
  double vX = 0, vZ = 0, theta = 0;
};

/// The control-volume force's period means (N): the box, the second box, and the lines'
/// profile drag (the part of their force without a vortical signature in the wake).
struct CvPeriodMean {
  Vec3 F = Vec3::Zero(), F_long = Vec3::Zero(), D_profile = Vec3::Zero();
  int n = 0;  ///< steps with a CV force (the run's first step has none)
};

/// Per-step values over the last period.
struct LastPeriod {
  std::vector<double> t_over_T, FX, FZ;                      ///< lines
  std::vector<double> FX_cv, FZ_cv, DX_profile, DZ_profile;  ///< control volume (if on)
  std::vector<double> x_cg, z_cg, pitch;  ///< the bird's CG (m, frame D) and pitch (rad)
};

/// How the solvers fared over the run.
struct SolverHealth {
  bool all_converged = true;  ///< every circulation solve converged
  long unconverged_steps = 0;
  double max_residual = 0;    ///< of the Newton solves (relative)
  long polar_extended = 0;    ///< point-steps outside the polar tables' alpha range
  long line_point_steps = 0;  ///< point-steps in all (both lines)
  long cfl_violations = 0;    ///< VPM steps above the Lagrangian CFL limit
  long extraction_fallbacks = 0, extraction_attempts = 0, baseline_switches = 0;
};

struct ControlVolumeSummary {
  std::vector<CvPeriodMean> periods;
  std::vector<wake::Box> boxes;  ///< as snapped to the grid
  std::array<int, 3> sub_grid_nodes{};
  double seconds = 0;  ///< wall time of the diagnostic
  long particles_outside = 0;
};

struct RunResult {
  Status status = Status::ok;
  std::string status_detail;
  long steps = 0, steps_per_period = 0;
  int mb_substeps = 0;
  std::size_t grid_nodes = 0, particles = 0;
  std::vector<PeriodMean> periods;
  LastPeriod last;
  /// Reference quantities at t = 0 (mid-downstroke): wing area of both wings S (m^2), mean
  /// chord c-bar = S / span (m), body drag (N), the bird's mass (kg).
  double S = 0, cbar = 0, span = 0, body_drag = 0, mass = 0;
  std::string polar;  ///< the polar's description
  SolverHealth health;
  bool has_cv = false;
  ControlVolumeSummary cv;
  StageTimes times;
  /// Wall time (s) of what the run does besides the steps: the frozen-wake slabs, and the
  /// per-step output (CSV rows, VTK poly data and images, line points, wing snapshots). The
  /// control volume's is cv.seconds.
  double frozen_wake_s = 0, output_s = 0;
  double wall_s = 0;
  /// Checkpoints written by this process, their total wall time (s) and the last one's size
  /// (bytes); the step a resumed run continued from (-1: not resumed).
  int checkpoints = 0;
  double checkpoint_s = 0;
  std::size_t checkpoint_bytes = 0;
  long resumed_from_step = -1;
  /// Every bird of spec.birds that flew (empty without spec.birds), in their order.
  std::vector<FormationRecord> birds;
};

class CvRecorder;
class Archive;

/// The coupled run as an object, for whoever drives it: run_coupled steps it to the end; a
/// controller runs it period by period, reads each period's means and sets a new gait target
/// between periods (a C² blend: bird/gait.hpp), all in one flow whose wake carries over.
/// spec.periods is the run's length (its last period gets the per-step record, line_points.csv
/// and the wing snapshots); finish() may be called earlier. The state is plain members (the
/// bird, the recorders, the step index), no statics: what a checkpoint saves.
///
/// Checkpoint: with spec.output.checkpoint_every = N > 0, after every N-th period (and the
/// last) the whole state goes to OUT/checkpoint.bin (checkpoint_<series>.bin for another time
/// series name; io/checkpoint.hpp: versioned, checksummed, replaced atomically), with the
/// program and scenario hash of the io::Output. When the Output is resuming
/// (io::Output::resuming) and that file exists, the constructor reads it (InputError if it is
/// damaged, or of another flapsim version or scenario), truncates the time series back to it,
/// restores the VTK collections and the state, and the run continues from its step: the rest
/// of the run, its outputs and result are those of the run that was not interrupted.
class CoupledRun {
 public:
  /// Builds the model and opens the outputs. Throws InputError for a bad spec.
  CoupledRun(const RunSpec& spec, io::Output& out, io::Progress& progress);
  ~CoupledRun();
  CoupledRun(const CoupledRun&) = delete;
  CoupledRun& operator=(const CoupledRun&) = delete;

  /// One flow step. False (nothing done) once the run has ended: spec.periods done, or a status
  /// other than ok (result().status says which). Throws RunError for a failed step.
  bool step();
  /// Steps to the end of the current period; false if the run ended before it.
  bool run_period();
  bool ended() const { return ended_; }

  /// From the current time on, move the gait smoothly to p (both wings of every bird, each
  /// with its phase lag; Gait::set_target).
  void set_gait_target(const bird::GaitParams& p);
  const bird::GaitParams& gait_target() const;

  CoupledBird& bird() { return bird_; }
  double period() const { return T_; }  ///< s
  long steps_per_period() const { return spp_; }
  long steps_done() const { return i_; }
  int periods_done() const { return int(res_.periods.size()); }
  /// Eq. 7 over the last completed period (needs periods_done() > 0).
  const PeriodMean& last_mean() const { return res_.periods.back(); }
  /// What the run has measured so far (completed by finish()).
  const RunResult& result() const { return res_; }

  /// A driver's own state in the run's checkpoints (a controller's loops and records): visit(a)
  /// runs with a writing Archive whenever a checkpoint is written, inside step(), before the
  /// driver has seen that step's report; and, if the run resumed, once now with a reading
  /// Archive on the state its checkpoint holds (InputError if it holds none), so that the
  /// driver then handles the report of the step the checkpoint followed (bird().report()) as
  /// the run that was not stopped did. Returns true when it restored. Call once, before the
  /// first step.
  bool checkpoint_with(std::function<void(Archive&)> visit);
  /// The run continues from a checkpoint (bird, flow, records and outputs restored).
  bool resumed() const { return res_.resumed_from_step >= 0; }

  /// Ends the run: closes the control-volume record (one extra step, not part of the run),
  /// writes the end-of-run outputs and returns the result. Once only.
  RunResult finish();

 private:
  RunSpec spec_;
  io::Output& out_;
  io::Progress& progress_;
  std::chrono::steady_clock::time_point w0_;  // start of the construction (wall time)
  CouplingOptions o_;
  std::vector<FormationBird> flying_;                // spec.birds that fly (alone: one)
  std::vector<std::unique_ptr<CoupledBird>> birds_;  // one per flying_ (at least one)
  std::vector<CoupledBird*> bird_ptrs_;
  CoupledBird& bird_;  // birds_[0]: the bird of the run's single-bird record and diagnostics
  std::vector<std::vector<liftingline::VortexParticle>> others_;  // [bird]: the others' bound
  double T_;                                                      // s, flapping period
  long spp_;                                                      // steps per period
  long nsteps_;                                                   // steps of spec.periods periods
  long snap_every_;
  RunResult res_;
  std::unique_ptr<CvRecorder> cv_;
  io::CsvWriter* csv_ = nullptr;
  io::CsvWriter* pts_csv_ = nullptr;
  std::unique_ptr<wake::FrozenWake> frozen_;
  nlohmann::json snaps_;
  control::PeriodAverage period_;  // eq. 7 of the PeriodMean's quantities, held over a step
  std::vector<control::PeriodAverage> bird_period_;  // [bird] of a formation: F_X, F_Z, M_Y, P
  std::vector<io::CsvWriter*> bird_csv_;             // [bird] of a formation, 0: csv_
  void record_bird(std::size_t k, const StepReport& r, long i, bool last);  // formation
  long i_ = 0;                                                              // steps done
  bool at_phase(long n) const;  // time index n is one of the last period's field phases
  bool ended_ = false, finished_ = false;
  std::string checkpoint_path() const;
  void write_checkpoint();
  void load_checkpoint(const io::CheckpointReader& r);
  void visit_state(Archive& a);                      // the run's own scalars and records
  std::function<void(Archive&)> driver_;             // checkpoint_with
  std::optional<std::vector<double>> driver_saved_;  // its state in the checkpoint resumed
};

/// The checkpoint file of a run whose per-step CSV is `series` (OutputSpec::series), relative to
/// its output folder: checkpoint.bin for "timeseries", checkpoint_<series>.bin otherwise.
std::string checkpoint_file(const std::string& series);

/// Runs spec.periods periods. Bird leaving the grid or tumbling ends the run early with that
/// status (not an exception). Throws InputError for a bad spec, RunError for a failed step.
RunResult run_coupled(const RunSpec& spec, io::Output& out, io::Progress& progress);

}  // namespace flapsim::coupling
