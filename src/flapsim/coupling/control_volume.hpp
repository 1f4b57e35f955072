// The control-volume force of the coupled bird (paper figure 14, appendix D eq. 17): the force
// the flow says the lifting lines exert, measured on boxes around the bird with
// wake::ControlVolumeForce, to compare with the lines' own (Kutta-Joukowski + profile drag)
// forces. A diagnostic only: it reads the flow and the lines and changes neither.
//
// Which fields eq. 17 needs. The box holds the lines, and the lines are the flow's bound
// vorticity, so omega and u must be the TOTAL field of the instant t_n of the line solve:
//   omega(t_n) = free wake at t_n + the sheet shed over [t_{n-1}, t_n] + the bound lines at t_n,
//   u(t_n)     = u_inf + the velocity of all of it,
// which is exactly what the VPM step t_n -> t_{n+1} starts from (coupling/step.hpp, stage 9).
// Without the bound vorticity the box would hold no body (and measure nothing but the wake's
// own impulse change); without the newest sheet the bound and shed loops would not close.
// VpmSolver::vorticity()/wake_velocity() hold the free wake only, and after CoupledBird::step()
// they have moved on to t_{n+1}, so:
//   before_step()  copies the free wake's omega and u (no free stream) at t_n, on the boxes;
//   after_step()   rebuilds the newest sheet and the bound lines from the lines (the particles
//                  liftingline hands the flow: shed_particles, bound_particles), spreads them
//                  with the flow's P2M kernel on a sub-grid holding the boxes, solves their
//                  velocity there (unbounded FFT Poisson with the flow's Green's function: the
//                  sources lie inside the sub-grid, so this is the free-space solution, the
//                  same as on the whole grid) and pushes the sum to each box's
//                  ControlVolumeForce.
// A grid that follows the bird (CouplingOptions::follow_body) carries the boxes with it: when
// the flow grid has moved by whole cells, before_step() moves the boxes by as much and starts
// their impulse record afresh (eq. 17's time derivative needs three samples of one box: the
// two rows around a move have no force).
// Cost per step: one vector Poisson solve on the sub-grid (a fraction of the flow grid), the
// P2M of a step's particles and the box integrals (docs/PERFORMANCE.md, "Coupling").
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "flapsim/coupling/step.hpp"
#include "flapsim/wake/control_volume.hpp"

namespace flapsim::coupling {

class BirdControlVolume {
 public:
  /// boxes (m, frame D): each must lie inside the flow grid with a node to spare; x_ref_D: the
  /// origin of x in eq. 17 (m). curl_of_u: use omega = curl u (finite differences) instead of
  /// the particles' omega, so that omega and u are exactly the pair the identities of eq. 17
  /// assume (the particle field is solenoidal only up to the reprojection interval).
  /// Throws InputError (where) if a box does not fit.
  BirdControlVolume(CoupledBird& bird, const std::vector<wake::Box>& boxes, const Vec3& x_ref_D,
                    const std::string& where, bool curl_of_u = false);
  ~BirdControlVolume();

  /// Call right before bird.step() (copies the free wake of t_n).
  void before_step(CoupledBird& bird);
  /// Call right after bird.step() returned the report of t_n (ok status).
  void after_step(CoupledBird& bird, double t_n);

  /// The force at the previous sample (t_{n-1}) once three samples are in.
  bool ready() const { return cv_.front().ready(); }
  const wake::ControlVolumeForce& box(std::size_t i) const { return cv_[i]; }
  std::size_t boxes() const { return cv_.size(); }
  const vpm::Grid& sub_grid() const { return sub_; }
  /// Wall time spent in before_step + after_step, s.
  double seconds() const { return seconds_; }
  /// Particles of the sheet and bound lines that fell outside the sub-grid (should be 0).
  long particles_outside() const { return outside_; }
  /// Times the boxes moved with the grid.
  int moves() const { return moves_; }

  /// Checkpoint (coupling/checkpoint.hpp): the boxes' impulse records and where they are, as
  /// blocks under prefix; load on a control volume built for the same bird and boxes.
  void save(io::CheckpointWriter& w, const std::string& prefix) const;
  void load(const io::CheckpointReader& r, const std::string& prefix);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  vpm::Grid sub_;
  std::vector<wake::ControlVolumeForce> cv_;
  std::vector<wake::Box> boxes_;  ///< m, frame D, where they are now
  Vec3 x_ref_ = Vec3::Zero();
  double rho_ = 0;
  Vec3 flow_origin_ = Vec3::Zero();  ///< m, the flow grid's origin the boxes are placed on
  int moves_ = 0;
  bool curl_of_u_ = false;
  double seconds_ = 0;
  long outside_ = 0;
};

/// Profile-drag part of the lines' force, N, frame D: sum over the points of
/// 1/2 rho |V_perp|^2 c C_D V_perp/|V_perp| times the span weight (liftingline/solve.hpp), the
/// force that has no vortical signature in the wake (paper section 2.2).
Vec3 profile_drag_force(const std::vector<liftingline::Line>& lines, double rho);

}  // namespace flapsim::coupling
