// VpmSolver: the vortex particle-mesh flow solver (paper section 2.2, eq. 1-4), for users.
//
// State: vortex particles (particles.hpp) in the domain frame D, which translates at U0 in +X;
// the free stream u_inf (e.g. (-U0, 0, 0)) is part of every velocity this class returns.
// One step(dt) = three stages of Williamson's low-storage RK3 on eq. 2-3; each stage does
//   P2M (interp.hpp) -> omega on the grid (+ bound vorticity) -> u = PoissonSolver::velocity
//   (poisson.hpp) + u_inf -> rhs = (grad u).omega_wake + nu lap omega_wake (stencil.hpp) ->
//   M2P of u and rhs -> dx_p/dt = u, dalpha_p/dt = V_p rhs.
// Then: outflow damping (options.outflow: omega <- curl(f u), i.e. alpha_p *= f plus the closure
// grad f x u on the zone's nodes), removal of particles leaving an unbounded edge, remeshing every
// remesh_interval steps (dropping particles below drop_threshold * max|alpha|), the regularisation
// filter every filter_interval steps, reprojection every reproject_interval steps (reproject.hpp),
// one Poisson solve of the new wake, and the diagnostics. Cost per step: 3 vector Poisson solves
// (+1 when the bound vorticity was changed; +1 on reprojection steps), 3 P2M and 3 M2P, 3
// stretching/diffusion sweeps.
//
// Bound vorticity (set_bound_vorticity): held by immersed lifting lines during the next step.
// It is added to the grid vorticity for every velocity solve of the step (it induces velocity
// on the wake) but is neither advected, stretched nor diffused, and the next step forgets it
// unless it is set again. Sampling (Include):
//   WakeOnly: u_inf + velocity of the free (particle) vorticity only -- what a lifting line
//             needs, since sampling its own smoothed bound vorticity adds a spurious
//             self-induction (docs/liftingline.md "Circulation"); the line then
//             adds the other segments' induction itself;
//   All:      u_inf + wake + bound vorticity (what the flow sees).
// Cost: the wake velocity of the current state is computed at the end of each step (and after
// add_particles, on first use: one solve); the bound velocity costs one solve on first use
// after set_bound_vorticity and is reused by the next step's first stage. Each sample then costs
// one M2P gather (64 nodes for M4') per point; a gradient sample 64 finite-difference gradients.
//
// Errors: NaN, or dt * max|grad u| above options.lcfl_blowup, throws RunError(step, quantity,
// ...). dt * max|grad u| above options.lcfl_limit is counted (cfl_violations(), and in the
// diagnostics) and the run goes on. Threads: OpenMP (omp_get_max_threads()); results are
// bit-identical for a given thread count (FftPlanner::Estimate) and equal to round-off across
// thread counts.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/vpm/diagnostics.hpp"
#include "flapsim/vpm/grid.hpp"
#include "flapsim/vpm/options.hpp"
#include "flapsim/vpm/particles.hpp"
#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/times.hpp"

namespace flapsim::vpm {

enum class Include { WakeOnly, All };

/// Everything of a VpmSolver that a step changes (solver_state.cpp), for checkpoints: a solver
/// built with the same options and given restore_state(save_state()) of another continues
/// bit-identically (same threads). The nodal wake vorticity is part of it (after a remeshing
/// the particles were made from it, and its P2M need not reproduce it to the last bit); its
/// velocity is solved again from it (the same solve as at the end of a step).
struct VpmState {
  Grid grid;  ///< where the grid is (re-centring moves its origin)
  Particles particles;
  bool wake_valid = false;  ///< omega_wake holds the current particles' nodal vorticity
  VectorField omega_wake;   ///< 1/s (empty unless wake_valid)
  std::size_t n_on_nodes = 0;
  bool omega_is_prefix = false;
  std::vector<std::size_t> node_of;
  bool has_bound = false;
  VectorField omega_bound;  ///< 1/s (empty unless has_bound)
  double t = 0;             ///< s
  long step = 0, cfl_violations = 0;
  bool diag_valid = false;
  Diagnostics diag;
  Vec3 total_dropped = Vec3::Zero(), total_outflow = Vec3::Zero(), total_lost = Vec3::Zero();
  VpmTimes times;  ///< the wall times and calls so far (they continue after a restore)
};

class VpmSolver {
 public:
  explicit VpmSolver(const VpmOptions& options);  ///< throws InputError on bad options
  ~VpmSolver();
  VpmSolver(const VpmSolver&) = delete;
  VpmSolver& operator=(const VpmSolver&) = delete;

  // ---- vorticity sources ---------------------------------------------------------------
  /// Adds particles at x_D (m) with strengths alpha (m^3/s). smoothing = 0: point particles
  /// (interpolated by the P2M kernel; volume h^3). smoothing = eps > 0 (m): each strength is
  /// spread over the nodes within 3 eps with Gaussian weights exp(-r^2/eps^2) normalised to sum
  /// 1 (so int omega is exact), and particles are created at those nodes. Every point must lie
  /// inside the grid (kernel support) in the unbounded directions.
  void add_particles(const std::vector<Vec3>& x_D, const std::vector<Vec3>& alpha,
                     double smoothing = 0.0);
  /// Adds a nodal vorticity field omega (1/s) as one particle per node (alpha = omega h^3),
  /// skipping nodes below drop_threshold * max|alpha|. For initial conditions.
  void add_vorticity_field(const VectorField& omega);
  /// Bound vorticity for the next step (replaces the previous one): points x_D (m), strengths
  /// alpha (m^3/s), spread like add_particles.
  void set_bound_vorticity(const std::vector<Vec3>& x_D, const std::vector<Vec3>& alpha,
                           double smoothing = 0.0);
  void clear_bound_vorticity();

  // ---- sampling ------------------------------------------------------------------------
  /// u_D (m/s, frame D, free stream included) at points x_D (m). Points must lie inside.
  void sample_velocity(const std::vector<Vec3>& x_D, std::vector<Vec3>& u_D,
                       Include include = Include::All);
  /// grad u (1/s), G(r, c) = du_r/dx_c, at points x_D: M2P of the nodal 4th-order gradients.
  void sample_velocity_gradient(const std::vector<Vec3>& x_D, std::vector<Mat3>& grad_D,
                                Include include = Include::All);

  // ---- time stepping -------------------------------------------------------------------
  /// Advances by dt (s) and returns the diagnostics of the new state. Throws RunError.
  const Diagnostics& step(double dt);
  /// Diagnostics of the current state (after the last step or source change).
  const Diagnostics& diagnostics();

  // ---- state and fields for output -----------------------------------------------------
  const VpmOptions& options() const;
  const Grid& grid() const;
  double time() const;
  long step_count() const;
  long cfl_violations() const;
  /// Wall time of the solver's parts since construction.
  const VpmTimes& times() const;
  const Particles& particles() const;
  /// The solver's evolving state, and its restoration on a solver of the same options (the
  /// grid's size and spacing must match: InputError otherwise).
  VpmState save_state() const;
  void restore_state(const VpmState& s);
  /// Replaces the particles (e.g. restoring a saved state); the caches are invalidated.
  void set_particles(const Particles& p);
  /// Nodal wake vorticity (1/s) of the current state.
  const VectorField& vorticity();
  /// Nodal velocity (m/s) of the wake vorticity, WITHOUT the free stream.
  const VectorField& wake_velocity();
  /// Q-criterion (1/s^2) of the wake velocity.
  void q_criterion(ScalarField& q);
  /// Applies the reprojection (reproject.hpp) to the current particles now (remeshes them).
  void reproject_now();
  /// Re-centring: moves the grid by whole cells, origin += h cells (frame D; unbounded axes
  /// only), so that a fixed-size domain follows a body drifting through D. Particles whose
  /// kernel support falls outside the moved grid are removed (counted in
  /// total_boundary_lost(); returned as int omega dV, m^3/s); particles on nodes stay on nodes.
  /// The outflow zone moves with the grid. Call between steps: the bound vorticity is
  /// forgotten (set it again). Nothing else changes: the velocity at a point is that of the
  /// old grid minus what the removed particles induced there (solver_shift.cpp).
  Vec3 shift_grid(const std::array<int, 3>& cells);
  /// Totals since construction: dropped by remeshing, removed by the outflow, lost at edges.
  Vec3 total_dropped() const;
  Vec3 total_outflow_removed() const;
  /// int omega dV (m^3/s) of the particles removed on leaving an unbounded edge of the grid.
  Vec3 total_boundary_lost() const;
  /// The Poisson solver behind every velocity solve of a step (same plans, Green's spectra and
  /// threads), e.g. to benchmark exactly that solve. Using it leaves the flow state unchanged.
  PoissonSolver& poisson_solver();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flapsim::vpm
