// The frozen-wake picture of section 5.1 (figure 12): what the wake would be if nothing in it
// moved once shed. Snapshots of the near wake -- the slab x in [x_start, x_start + width] of the
// domain frame D just behind the bird -- are taken at successive times t_i; at a later time t
// each is carried downstream by the free stream, -U0 (t - t_i) along X, and the slabs are laid
// side by side. Comparing that field with the computed one shows what the frozen-wake
// assumption misses (the tip vortices rising where the lift drops, the root vortices' mutual
// induction: figure 13).
// The assembled value at a node x is the most recent snapshot whose slab contains
// x + U0 (t - t_i), interpolated linearly in X between its nodes (exact when U0 (t - t_i) is a
// whole number of grid spacings); nodes no snapshot reaches are zero.
#pragma once

#include <vector>

#include "flapsim/vpm/grid.hpp"

namespace flapsim::wake {

class FrozenWake {
 public:
  /// grid: the VPM grid (frame D); slab [x_start_D, x_start_D + width] (m); u0: the speed at
  /// which the wake leaves along -X in D (m/s, > 0: the free stream is (-u0, 0, 0)).
  FrozenWake(const vpm::Grid& grid, double x_start_D, double width, double u0);

  /// Records the slab of omega (1/s) at time t_s (s, increasing).
  void add_snapshot(double t_s, const vpm::VectorField& omega);
  /// The frozen wake on the whole grid at time t_s (>= the last snapshot).
  vpm::VectorField assemble(double t_s) const;
  std::size_t snapshots() const { return snaps_.size(); }

  struct Snapshot {
    double t;               ///< s
    vpm::VectorField slab;  ///< 1/s, nodes i0..i1 along X, all of Y and Z
  };
  /// The snapshots so far (checkpoints): restore(list()) on a frozen wake of the same grid
  /// and slab continues exactly; InputError for slabs of another size.
  const std::vector<Snapshot>& list() const { return snaps_; }
  void restore(std::vector<Snapshot> snaps);
  /// Values per component of one slab.
  std::size_t slab_size() const;

 private:
  vpm::Grid grid_;
  int i0_, i1_;
  double u0_;
  std::vector<Snapshot> snaps_;
};

}  // namespace flapsim::wake
