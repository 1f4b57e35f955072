// VpmSolver::Impl: the state and buffers of the vortex particle-mesh solver (solver.hpp), and
// the stages of its step, each defined in the file named for it:
//   solver.cpp          construction, option checks, caches (wake/bound velocity), diagnostics,
//                       the public accessors
//   solver_sources.cpp  vorticity sources: particles, nodal fields, bound vorticity (deposit)
//   solver_sampling.cpp velocity and velocity-gradient samples at points (M2P)
//   solver_step.cpp     the RK3 step: per stage P2M -> Poisson -> stretching/diffusion -> M2P
//                       -> particle update, then the end-of-step sequence
//   solver_outflow.cpp  after advection: outflow damping, periodic wrap, particles leaving the
//                       grid; the outflow closure grad f x u on the zone's nodes
//   solver_remesh.cpp   remeshing (particles from the nodal vorticity) and reprojection
//   solver_shift.cpp    re-centring: the grid moved by whole cells under the particles
// Private to the vpm library: only the solver's own files include it.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <utility>
#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/vpm/diagnostics.hpp"
#include "flapsim/vpm/grid.hpp"
#include "flapsim/vpm/interp.hpp"
#include "flapsim/vpm/options.hpp"
#include "flapsim/vpm/particles.hpp"
#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/solver.hpp"
#include "flapsim/vpm/stencil.hpp"

namespace flapsim::vpm {

/// Adds the wall time of its scope to a VpmTimes part and counts one call.
class ScopedTime {
 public:
  explicit ScopedTime(VpmTimes::Part& part) : part_(part), t0_(Clock::now()) {}
  ~ScopedTime() {
    part_.s += std::chrono::duration<double>(Clock::now() - t0_).count();
    ++part_.calls;
  }
  ScopedTime(const ScopedTime&) = delete;
  ScopedTime& operator=(const ScopedTime&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  VpmTimes::Part& part_;
  Clock::time_point t0_;
};

struct VpmSolver::Impl {
  VpmOptions opt;
  std::array<bool, 3> periodic;
  bool fully_unbounded;
  PoissonSolver poisson;
  Interpolator interp;
  Stencils st;
  Particles p;
  std::array<std::vector<double>, 3> qx, qa, up, rp;
  VectorField omega_w, u_w, rhs;        // wake vorticity, velocity (no u_inf), scratch
  VectorField omega_b, u_b, omega_sum;  // bound vorticity, its velocity, wake + bound
  bool has_bound = false, bound_valid = false, wake_valid = false, diag_valid = false;
  // Particles [0, n_on_nodes) sit exactly on their nodes node_of[q] (after remeshing, until they
  // move; particles added since, e.g. a lifting line's shed sheet, come after them): M2P at
  // them is a plain read of the nodal values (M4' and M6' interpolate: W(0) = 1, W(+-1, +-2,
  // ...) = 0), and while omega_is_prefix their P2M is omega_w itself, the nodal vorticity they
  // were made from, so a stage's P2M only has to add the particles after them.
  std::size_t n_on_nodes = 0;
  bool omega_is_prefix = false;
  std::vector<std::size_t> node_of;
  std::vector<double> scratch;
  Particles tail;            // stage_fields: the particles added after the remeshed ones
  Particles source_scratch;  // deposit: point sources as particles
  std::vector<std::pair<std::size_t, double>> source_nodes;  // deposit: one Gaussian's nodes
  std::vector<char> keep;  // post_advection: particle still inside the grid
  std::vector<double> f6;  // stage velocity (no u_inf) and rhs interleaved per node (6 values)
  ScalarField div_scratch, phi_scratch;
  double t = 0.0;
  long nstep = 0;
  long cfl_violations = 0;
  Diagnostics diag;
  VpmTimes times;
  Vec3 tot_dropped = Vec3::Zero(), tot_outflow = Vec3::Zero(), tot_lost = Vec3::Zero();

  explicit Impl(const VpmOptions& o);  // throws InputError on bad options

  // ---- caches and checks (solver.cpp) --------------------------------------------------
  /// Throws std::invalid_argument unless x lies inside the interpolation region.
  void check_inside(const Vec3& x, const char* what) const;
  /// omega_w, u_w of the current particles (one P2M and one solve unless still valid).
  void ensure_wake();
  /// u_b of the bound vorticity (one solve unless still valid).
  void ensure_bound();
  /// The particles changed: the wake fields and the diagnostics must be recomputed.
  void invalidate();
  /// Diagnostics of the current state; throws RunError on non-finite fields.
  void fill_diagnostics(Diagnostics& d);

  // ---- vorticity sources (solver_sources.cpp) ------------------------------------------
  /// Adds the Gaussian-spread (eps > 0) or kernel-interpolated (eps = 0) strengths to acc (1/s).
  void deposit(const std::vector<Vec3>& x, const std::vector<Vec3>& alpha, double eps,
               VectorField& acc);

  // ---- the RK3 step (solver_step.cpp) --------------------------------------------------
  /// One RK stage's fields on the grid: u_w (no u_inf) and rhs into f6. Returns max|grad u|.
  double stage_fields(int s);
  /// M2P of the stage velocity and right-hand side (f6) at the particles into up, rp.
  void m2p_stage();
  /// Particles [first, size) of p, copied into out.
  void tail_particles(std::size_t first, Particles& out) const;
  const Diagnostics& step(double dt);

  // ---- after advection (solver_outflow.cpp) --------------------------------------------
  /// Outflow damping of the particles, periodic wrap, removal of particles leaving the grid.
  void post_advection(double dt, Diagnostics& d);
  /// The outflow closure grad f x u added to the nodal vorticity (and as particles when the
  /// step does not remesh).
  void outflow_closure(double dt, bool remeshing, Diagnostics& d);

  // ---- remeshing and reprojection (solver_remesh.cpp) ----------------------------------
  /// Replaces the particles by one per node of omega above threshold * max|omega|.
  void particles_from_grid(VectorField& omega, double threshold, Vec3& dropped,
                           double& dropped_abs);
  /// Reprojects w to a solenoidal field (options.reprojection: curl or gradient method).
  void reproject(VectorField& w);

  // ---- re-centring (solver_shift.cpp) --------------------------------------------------
  /// Moves the grid by whole cells; returns int omega dV (m^3/s) of the particles left out.
  Vec3 shift_grid(const std::array<int, 3>& cells);
};

}  // namespace flapsim::vpm
