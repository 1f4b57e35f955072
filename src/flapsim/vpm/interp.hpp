// Particle <-> mesh interpolation (paper section 2.2: "high order schemes are used to pass the
// information back and forth between the particles and the grid").
//
// P2M spreads particle strengths onto the grid nodes, omega(node) = sum_p alpha_p W(x - x_p)/h^3;
// M2P gathers nodal fields at arbitrary points, f(x) = sum_nodes f(node) W(x - node). W is the
// tensor product of the 1-D kernel (kernels.hpp). In a periodic direction indices wrap (period
// n*h); in an unbounded direction nodes outside the grid receive/give nothing (callers keep
// vorticity away from the edges: the solver deletes particles whose support leaves the grid).
//
// Determinism: P2M scatters block by block along z (blocks of `support` slabs, even blocks then
// odd blocks, each block serially), so each node receives its contributions in an order that
// depends on neither the thread count nor the scheduling: results are bit-identical for any
// number of threads. M2P is a pure gather (per point).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "flapsim/vpm/grid.hpp"
#include "flapsim/vpm/kernels.hpp"
#include "flapsim/vpm/particles.hpp"

namespace flapsim::vpm {

class Interpolator {
 public:
  /// grid: the mesh; periodic[a]: direction a wraps (period n[a]*h); kernel: M4' or M6'.
  Interpolator(const Grid& grid, std::array<bool, 3> periodic, Kernel kernel);

  Kernel kernel() const { return kernel_; }
  const Grid& grid() const { return grid_; }
  const std::array<bool, 3>& periodic() const { return periodic_; }

  /// P2M: omega (1/s, resized to the grid) = sum_p alpha_p W / h^3. With accumulate = true the
  /// particles are added to what omega holds.
  void p2m(const Particles& p, VectorField& omega, bool accumulate = false);

  /// M2P: for each point q (positions x[0..2][q], m, frame D) and each field f in `fields`,
  /// out[f][q] = interpolated value. `fields` are nodal arrays of the grid's size.
  void m2p(const std::vector<const double*>& fields, const std::array<const double*, 3>& x,
           std::size_t npoints, const std::vector<double*>& out) const;

  /// M2P from nf interleaved nodal fields, f[nf * node + c] (c < nf <= 16), into out[c][q]:
  /// one gather of all components per stencil node (the solver's fused velocity + rhs M2P).
  void m2p_interleaved(const double* f, int nf, const std::array<const double*, 3>& x,
                       std::size_t npoints, const std::vector<double*>& out) const;

  /// True when the kernel support of point x (m, frame D) lies inside the grid in every
  /// unbounded direction (periodic directions always qualify).
  bool inside(const std::array<double, 3>& x) const;
  /// Wraps coordinate x_a (m) into [origin, origin + n h) for a periodic axis; unchanged otherwise.
  double wrap(int axis, double xa) const;

 private:
  Grid grid_;
  std::array<bool, 3> periodic_;
  Kernel kernel_;
  // Scratch for the P2M ordering (particle indices sorted by z block).
  std::vector<std::size_t> order_;
  std::vector<std::size_t> block_start_, fill_;
  std::vector<int> block_of_;
  std::vector<double> scatter3_;  // P2M target: interleaved components, padded z-planes
};

}  // namespace flapsim::vpm
