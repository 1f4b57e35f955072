// coupling: the bird-flow time loop (paper section 2.3; DESIGN.md "coupling"; docs/coupling.md).
//
// One flow step from t_n to t_{n+1} = t_n + dt is these named stages, in this order:
//   1. gait          the wings' prescribed q, q̇, q̈ at t_n (bird::gait_motion; the multibody
//                    state already sits at t_n);
//   2. multibody     forward kinematics of the state at t_n (positions of bones and feathers);
//   3. geometry      wing contours of both wings (geometry::build_wing_contour from the
//                    skeleton and feather tips; the left wing is the mirror image);
//   4. lines         lifting-line extraction (appendix C, warm-started from the previous step,
//                    with the forearm twist of the wrist rotation) and the point velocities: by
//                    default the contour's motion under each section over the step
//                    (geometry::contour_motion), or the paper's first-order differences of the
//                    line points (CouplingOptions::contour_velocities = false);
//   5. flow sample   u at the line points: VpmSolver::sample_velocity(WakeOnly) (free stream +
//                    free vorticity); the lines add their own other segments (Biot-Savart)
//                    inside the circulation solve;
//   6. circulation   liftingline::solve_step with the AS6092 polars (Re per point), forces;
//   7. feathers      each point's force (+ section moment) to its nearest feather (force at
//                    the centre + moment), body drag (eq. 5) at the body's CoG, gravity (in
//                    the multibody model); then the joint torques and power at t_n;
//   8. multibody step  RK4 substeps t_n -> t_{n+1}, loads held constant in I;
//   9. vpm step      the shed particles of step 6 are added, the bound vorticity set, and the
//                    VPM advances t_n -> t_{n+1}.
// Several birds in one flow (a formation, coupling/run.hpp): each bird is its own CoupledBird on
// the one VpmSolver (the constructor with a shared flow); each runs stages 1-8 (step_lines),
// then advance_flow steps the flow once with every bird's shed and bound vorticity. In stage 5
// a bird's lines sample the wake (all birds' shed vorticity) and, through set_other_bound, the
// other birds' bound vorticity of the previous step (the one the flow held over its last step:
// every bird sees the same instant whatever the order of the birds; one step of lag, as for
// the loads). step() is step_lines() and advance_flow({this}): one bird is the same code.
// Accuracy and lag: the coupling is explicit and staggered. The loads computed at t_n are held
// over [t_n, t_{n+1}] by the multibody (its RK4 is O(dt_mb^4) for given loads, but the loads
// are a zeroth-order hold: O(dt) lag); the line velocities are backward differences (O(dt));
// the shed sheet covers [t_{n-1}, t_n] and enters the flow when it steps to t_{n+1}: the line
// sees its own newest shed vorticity through its sheet Biot-Savart, not through the grid. The
// scheme is therefore first order in dt overall, with a coupling lag of one flow step between
// the aerodynamic load and the structure's response (the paper's loose coupling, section 2.3).
//
// Frames: the multibody's inertial frame I is the flow frame D (both move with the domain at
// U0; the air comes at (-U0, 0, 0)). With all body coordinates locked (default) the body sits
// at its lock values. Freed body coordinates fly; the run checks each step that the bird is
// inside the flow grid (margin: the kernel support) and upright (|pitch|, |roll| < 90 deg) and
// otherwise stops (Status::left_domain / tumbled): not an exception, the summary says which
// step and quantity.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "flapsim/bird/bird.hpp"
#include "flapsim/bird/power.hpp"
#include "flapsim/core/air.hpp"
#include "flapsim/coupling/wing_geometry.hpp"
#include "flapsim/geometry/body_drag.hpp"
#include "flapsim/geometry/wing_contour.hpp"
#include "flapsim/liftingline/solve.hpp"
#include "flapsim/multibody/integrator.hpp"
#include "flapsim/polar/polar.hpp"
#include "flapsim/vpm/options.hpp"
#include "flapsim/vpm/times.hpp"

namespace flapsim::vpm {
class VpmSolver;
}
namespace flapsim::io {
class CheckpointWriter;
class CheckpointReader;
}  // namespace flapsim::io

namespace flapsim::coupling {

// Resolution: the flow grid's spacing h (vpm.grid.h) is the one spacing of the model: the
// lines shed panels of about h, with the core and particle volume of the grid (line.spacing,
// line.delta = vpm.eps_over_h h, line.particle_volume = h^3 are set from it). coupling/
// resolution.hpp sizes the grid and dt for a run.
struct CouplingOptions {
  bird::BirdSpec bird;    ///< feathers must be on; body roles Locked by default; its anatomy
                          ///< holds the body drag's C_D and frontal area (eq. 5)
  bird::GaitParams gait;  ///< rad, Hz
  bird::GaitRelations relations;
  double gait_blend_time = bird::kGaitBlendTime;  ///< s, transitions between gait parameters
  double U0 = 15.0;           ///< m/s, flight speed (free stream (-U0, 0, 0) in D)
  double rho = kAirDensity;   ///< kg/m^3
  double nu = kAirViscosity;  ///< m^2/s
  double dt = 0.0;            ///< s, flow step
  int mb_substeps = 1;        ///< multibody RK4 steps per flow step
  int line_points = 24;       ///< lifting-line points per wing (root and tip included)
  /// Start each step's extraction with the previous step's tangent baseline (true) or always
  /// with 1 chord (false); see extract_wing_line.
  bool sticky_baseline = true;
  /// Line point velocities from the contour's motion under each section (default; geometry::
  /// contour_motion) or, false, from the line points' finite differences (the paper's scheme).
  bool contour_velocities = true;
  /// The domain follows the bird: after each step the grid is moved by whole cells
  /// (vpm::VpmSolver::shift_grid) when the body's CoG has drifted more than one cell from where
  /// it sat in the grid at the start (follow_cells), so that a free bird stays where the
  /// domain was sized for it; vorticity leaving at the back is removed (counted), nothing is
  /// lost at the front. Off by default (a fixed bird never drifts).
  bool follow_body = false;
  vpm::VpmOptions vpm;           ///< grid, kernels, outflow; u_inf and nu are set from U0, nu
  liftingline::LineParams line;  ///< rho, nu, spacing, delta, particle_volume set from above
  std::shared_ptr<const polar::Polar> polar;  ///< AS6092 (TabulatedPolar)
};

/// Wall time of each stage, s (accumulated over all steps): gait_multibody = stages 1-2,
/// geometry = 3 (the wing contours), lines = 4 (extraction with its retries, twist, finite
/// differences), flow_sample = 5, circulation = 6, feathers = 7 (force transfer, body drag,
/// torques and power), multibody_step = 8, vpm_step = 9. vpm: the flow solver's own split of
/// stages 5 and 9 (VpmSolver::times() at the end of the last step).
struct StageTimes {
  double gait_multibody = 0, geometry = 0, lines = 0, flow_sample = 0, circulation = 0,
         feathers = 0, multibody_step = 0, vpm_step = 0;
  vpm::VpmTimes vpm;
  double total() const {
    return gait_multibody + geometry + lines + flow_sample + circulation + feathers +
           multibody_step + vpm_step;
  }
};

enum class Status { ok, left_domain, tumbled };

/// How the body's six coordinates (bird::BodyCoord order: x, y, z in m, yaw, pitch, roll in rad,
/// frame D) move from a given time on (CoupledBird::set_body_motion):
///   Locked      held at the value it has then (rate 0);
///   Prescribed  q = q_then + rate (t - t_then): a straight flight at `rate` (m/s or rad/s);
///   Free        flies (forward dynamics from its current value and rate).
struct BodyMotion {
  std::array<multibody::Role, 6> role{multibody::Role::Locked, multibody::Role::Locked,
                                      multibody::Role::Locked, multibody::Role::Locked,
                                      multibody::Role::Locked, multibody::Role::Locked};
  std::array<double, 6> rate{};  ///< m/s or rad/s, Prescribed only
};

/// What one step measured (at t_n, the time of the line solve).
struct StepReport {
  double t = 0;                      ///< s
  Vec3 force_line = Vec3::Zero();    ///< N, both lines, frame I
  std::array<Vec3, 2> force_wing{};  ///< N, per wing
  Vec3 moment_cog = Vec3::Zero();    ///< N m, lines' forces + section moments, about CoG
  Vec3 drag_body = Vec3::Zero();     ///< N, eq. 5
  /// N m, the wings' weight (bones; feathers are massless) about the CoG, frame I: with the
  /// lines' moment, the moment a free body would feel on average (the inertial part averages
  /// out over a period of a periodic gait).
  Vec3 moment_weight_cog = Vec3::Zero();
  std::array<std::array<double, bird::kWingJoints>, 2> tau{};  ///< N m, [side][joint]
  std::array<double, 2> power_wing{};  ///< W, sum tau qd of the 6 joints (+twist work)
  double power = 0;                    ///< W, both wings
  double power_aero = 0;     ///< W, -sum F_k . v_k over the line points (work done on the air)
  double power_dampers = 0;  ///< W, dissipated by the feather dampers (bird::feather_dissipation)
  /// The whole bird's centre of gravity (m, frame D) and its velocity (m/s, frame D), and the
  /// body's pitch (rad, nose up > 0) at t_n: the state of the longitudinal flight.
  Vec3 x_cg = Vec3::Zero(), v_cg = Vec3::Zero();
  double pitch = 0;
  int newton_iterations = 0;
  double newton_residual = 0;  ///< final max|Gamma_KJ - Gamma| / max|Gamma_KJ|
  bool converged = true;
  int extraction_iterations = 0;
  int extraction_attempts = 0;           ///< both wings (2 = both converged at the first try)
  int extraction_fallbacks = 0;          ///< wings whose line is the re-projected first guess
  int extraction_baseline_switches = 0;  ///< wings whose line changed tangent baseline
  long polar_extended = 0;
  std::size_t particles = 0;
  Status status = Status::ok;
  std::string status_detail;  ///< quantity that failed, if any
};

struct BirdCheckpoint;  // step_checkpoint.cpp

class CoupledBird {
 public:
  explicit CoupledBird(const CouplingOptions& o);  ///< settles the feathers at t = 0
  /// A bird in a flow it shares with other birds (a formation): flow must have been built with
  /// the options of o (grid, kernels, free stream); nothing of the flow is changed here.
  CoupledBird(const CouplingOptions& o, std::shared_ptr<vpm::VpmSolver> flow);
  ~CoupledBird();
  CoupledBird(const CoupledBird&) = delete;
  CoupledBird& operator=(const CoupledBird&) = delete;

  /// One flow step (stages 1-9). Returns the report of t_n. After a status other than ok the
  /// state is not advanced. Throws RunError for NaN / blow-up (from the solvers).
  const StepReport& step();

  /// Formation (see the top of this file): stages 1-8 of a step and the vorticity it gives the
  /// flow (shed(), bound()); the flow is not advanced. After a status other than ok nothing
  /// was advanced. Then advance_flow once for all the birds of the flow.
  const StepReport& step_lines();
  /// Stage 9 for the birds of one flow, after each one's step_lines(): every bird's shed
  /// particles are added (in the order of birds), their bound vorticity set together, and the
  /// flow steps once (its wall time is counted in birds[0]'s times). follow_body needs one bird.
  static void advance_flow(const std::vector<CoupledBird*>& birds);
  /// The particles of the last step_lines: the sheet shed over the step and the bound lines
  /// (x m, alpha m^3/s, frame D), as handed to the flow.
  const std::vector<liftingline::VortexParticle>& shed() const { return shed_; }
  const std::vector<liftingline::VortexParticle>& bound() const { return bound_; }
  /// Stage 5 adds the velocity of these particles (m, m^3/s, frame D; the regularised kernel of
  /// the lines' core, liftingline::particle_velocity) to the flow sample: the other birds'
  /// bound vorticity, which the flow's WakeOnly sample leaves out. nullptr or empty: none. The
  /// pointer must stay valid until the next step_lines.
  void set_other_bound(const std::vector<liftingline::VortexParticle>* p) { other_bound_ = p; }
  /// The flow sample of the last step at the lines' points (m/s, frame D, [side][point] in the
  /// solver's order: right root -> tip, left tip -> root): free stream + wake + the other birds'
  /// bound vorticity; and the part of it from the other birds' bound vorticity alone.
  const std::vector<std::vector<Vec3>>& flow_sample() const { return u_flow_; }
  const std::vector<std::vector<Vec3>>& other_bound_sample() const { return u_other_; }

  /// From time t_s (s, not before the last call; normally the current state().t) on, both
  /// wings move smoothly to the gait p (bird::Gait::set_target: a C² blend over
  /// options().gait_blend_time, so q, q̇, q̈ have no step).
  void set_gait_target(double t_s, const bird::GaitParams& p) { gait_.set_target(t_s, p); }
  const bird::Gait& gait() const { return gait_; }

  /// From the current time on, the body's coordinates move as m says (the longitudinal ones
  /// freed after the fixed-body periods of a trim, a straight flight imposed for a while). The
  /// multibody model is rebuilt with the new roles (the state, the wake and the lines carry
  /// over); a coordinate switched from Prescribed to Free starts with its prescribed rate, one
  /// switched to Locked stops where it is. Throws InputError for a role other than Locked,
  /// Prescribed or Free.
  void set_body_motion(const BodyMotion& m);
  const BodyMotion& body_motion() const { return body_; }
  /// Dampers on the body coordinates (N s/m for x, y, z; N m s/rad for the angles; 0: none):
  /// a load -C_i (q̇_i - rate_i) along each coordinate's axis (rate: m/s or rad/s), applied with
  /// the step's loads. A soft release: a freed body starts with the rates of the held one, not
  /// those of its periodic motion, and the difference (a drift of the mean pitch and speed
  /// away from the rates at the release) is damped out while C is faded to zero.
  void set_body_damping(const std::array<double, 6>& C, const std::array<double, 6>& rate = {}) {
    body_damping_ = C;
    body_damping_rate_ = rate;
  }

  const StepReport& report() const { return r_; }  ///< of the last step
  const CouplingOptions& options() const { return o_; }
  const bird::Bird& bird() const { return bird_; }
  const multibody::State& state() const { return s_; }
  /// Kinematics of the state at the time of the last line solve (t_n of the last step).
  const multibody::Data& data_at_lines() const { return d_lines_; }
  const multibody::Loads& loads() const { return loads_; }  ///< applied at the last step
  const std::vector<liftingline::Line>& lines() const { return lines_; }  ///< [side]
  const std::array<geometry::LiftingLine, 2>& extracted() const { return line_; }
  vpm::VpmSolver& flow() { return *flow_; }
  std::shared_ptr<vpm::VpmSolver> shared_flow() const { return flow_; }  ///< for a formation
  const StageTimes& times() const { return times_; }
  /// Cells the grid has moved so far to follow the body (CouplingOptions::follow_body).
  const std::array<int, 3>& grid_shift_cells() const { return shift_; }
  long steps() const { return n_; }
  Vec3 cog() const;  ///< m, body centre of gravity at the last line solve
  /// The whole bird's centre of gravity (m) and its velocity (m/s), frame D, of kinematics d.
  void bird_cg(const multibody::Data& d, Vec3& x, Vec3& v) const;

  /// Checkpoint (coupling/checkpoint.hpp; step_checkpoint.cpp): save writes, as blocks under
  /// prefix, everything a step carries over to the next (the multibody state and the last
  /// kinematics, the gait's transitions, the body's motion, the lines and their previous
  /// extraction, the flow); load restores it on a bird built from the same options, which
  /// then steps on bit-identically. Throws InputError if the saved state does not fit.
  void save(io::CheckpointWriter& w, const std::string& prefix) const;
  void load(const io::CheckpointReader& r, const std::string& prefix);

 private:
  // The stages of step(), in order (see the top of this file).
  bool pose_at_t_n();  ///< 1-2; false (status set) if the bird tumbled or left the grid
  void body_prescribed(double t, VecX& q, VecX& qd, VecX& qdd) const;  ///< BodyMotion
  void extract_lines();                                                ///< 3-4
  void sample_flow();                                                  ///< 5
  void solve_circulation();                                            ///< 6
  void load_the_feathers();                                            ///< 7
  void advance_multibody();                                            ///< 8
  void collect_vorticity();  ///< 9, this bird's part: the shed and bound particles
  void end_flow_step();      ///< 9, after the flow step: follow the body, counters
  /// The members a step changes, each with its field of the checkpoint's copy, in one order:
  /// f(member, field) for each, for save and load alike (step_checkpoint.cpp).
  template <class Self, class F>
  static void each_saved(Self& bird, BirdCheckpoint& c, F&& f);

  CouplingOptions o_;
  bird::Bird bird_;
  bird::Gait gait_;
  multibody::PrescribedMotion motion_;  ///< the gait and the Prescribed body coordinates
  BodyMotion body_;
  std::array<double, 6> body_q0_{};  ///< m or rad: Prescribed body coordinates at body_t0_
  double body_t0_ = 0;               ///< s
  std::array<double, 6> body_damping_{}, body_damping_rate_{};  ///< set_body_damping
  multibody::State s_;
  multibody::Integrator integ_;
  multibody::Data d_, d_lines_;
  std::array<geometry::WingContour, 2> contour_prev_;  ///< the previous step's contours
  multibody::Loads loads_;
  std::shared_ptr<vpm::VpmSolver> flow_;  ///< own, or shared with the birds of a formation
  std::vector<liftingline::Line> lines_;
  std::array<geometry::LiftingLine, 2> line_, prev_;
  std::array<double, 2> baseline_{1.0, 1.0};  ///< tangent baseline of the previous line
  geometry::BodyDragParams drag_;
  // Buffers of the stages, allocated once.
  VecX qdd_;
  std::vector<Vec3> x_, u_;                     ///< line points (m) and their flow velocity (m/s)
  std::vector<Vec3> load_x_, load_f_, load_m_;  ///< one line's points (m), forces (N), moments
  std::vector<Vec3> px_, pa_;                   ///< particles for the flow: x (m), alpha (m^3/s)
  std::vector<std::vector<Vec3>> u_flow_;       ///< [side][point]
  std::vector<std::vector<Vec3>> u_other_;      ///< [side][point], the other birds' bound part
  const std::vector<liftingline::VortexParticle>* other_bound_ = nullptr;
  std::vector<liftingline::VortexParticle> shed_, bound_;
  StageTimes times_;
  Vec3 cog0_ = Vec3::Zero();    ///< m, the body's CoG at the start (follow_body)
  std::array<int, 3> shift_{};  ///< cells the grid has moved (follow_body)
  StepReport r_;
  long n_ = 0;
};

/// The grid shift that keeps a body followed (CouplingOptions::follow_body): per axis, the
/// whole cells (of h m) by which the grid should have moved for a drift of drift_m (m, frame D,
/// from the start) given that it has moved `current` cells. A dead band of one cell around the
/// current position keeps a bird oscillating about a cell boundary from moving the grid to and
/// fro: the grid moves only once the drift is more than a cell away from it.
std::array<int, 3> follow_cells(const Vec3& drift_m, double h, const std::array<int, 3>& current);

/// Sum of the applied point loads about point o (m): total force (N) and moment (N m), frame I.
/// loads' points are converted with the kinematics d (positions of the frames).
void total_load(const multibody::Loads& loads, const multibody::Data& d, const Vec3& o, Vec3& force,
                Vec3& moment);

}  // namespace flapsim::coupling
