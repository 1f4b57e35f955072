// Fourth-order centred finite differences on the grid (paper section 2.2: "the spatial
// derivatives in the right-hand side of equation 3 are computed on a grid, using fourth order
// centred finite differences").
//
// D1 (first derivative along one axis): (f[i-2] - 8 f[i-1] + 8 f[i+1] - f[i+2]) / (12 h).
// D2 (second derivative): (-f[i-2] + 16 f[i-1] - 30 f[i] + 16 f[i+1] - f[i+2]) / (12 h^2).
// Periodic axes wrap. Unbounded axes: D1 closes with second-order stencils at the two nodes of
// each end (one-sided at the end node); D2 extends the field by zero outside the grid (it is
// applied to vorticity, which vanishes there). Each D1 acts on its own index only, so D1 along
// different axes commute exactly and div(curl(.)) built from them is zero to round-off: the
// reprojection (reproject.hpp) relies on that.
//
// All loops run over z slabs with OpenMP; maxima are reduced slab by slab and then serially, so
// results do not depend on the thread count.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/vpm/grid.hpp"

namespace flapsim::vpm {

class Stencils {
 public:
  /// Requires n >= 5 on unbounded axes.
  Stencils(const Grid& grid, std::array<bool, 3> periodic);

  const Grid& grid() const { return grid_; }
  const std::array<bool, 3>& periodic() const { return periodic_; }

  /// rhs = (grad u) . omega + nu lap(omega) (eq. 3 integrand, 1/s^2): the stretching
  /// (omega . grad) u plus diffusion. u in m/s, omega in 1/s, nu in m^2/s. Returns
  /// max over nodes of the Frobenius norm |grad u| (1/s), for the Lagrangian CFL.
  double stretching_diffusion(const VectorField& u, const VectorField& omega, double nu,
                              VectorField& rhs) const;
  /// The same sweep (same values, same max|grad u|), written interleaved for a fused M2P:
  /// f6[6 id + r] = u_r, f6[6 id + 3 + r] = rhs_r at node id (f6 resized to 6 grid.size()).
  double stretching_diffusion_interleaved(const VectorField& u, const VectorField& omega, double nu,
                                          std::vector<double>& f6) const;
  /// w = curl(u) (D1 differences).
  void curl(const VectorField& u, VectorField& w) const;
  /// d = div(w) (D1 differences).
  void divergence(const VectorField& w, ScalarField& d) const;
  /// max |div(w)| over nodes, without storing the field.
  double max_divergence(const VectorField& w) const;
  /// Velocity gradient at node (i, j, k): G(r, c) = d u_r / d x_c (1/s).
  Mat3 gradient_at(const VectorField& u, int i, int j, int k) const;
  /// Q-criterion Q = (|Omega|^2 - |S|^2)/2 (1/s^2) of the velocity field u (m/s).
  void q_criterion(const VectorField& u, ScalarField& q) const;
  /// Filter (regularisation.hpp): f <- prod_axes (1 - sigma/16 delta^4) f along each axis in
  /// turn (delta^4 = the 5-point fourth difference; zero extension on unbounded axes).
  /// Transfer function per axis 1 - sigma sin^4(k h / 2); sigma in [0, 1]. scratch is resized.
  void filter4(VectorField& f, double sigma, std::vector<double>& scratch) const;

 private:
  struct Axis {
    std::vector<std::array<int, 5>> off;    // neighbour offsets (in nodes along the axis)
    std::vector<std::array<double, 5>> d1;  // D1 weights
    std::vector<std::array<double, 5>> d2;  // D2 weights (zero outside unbounded grid)
    std::vector<std::array<double, 5>> f4;  // delta^4 weights (zero outside unbounded grid)
  };
  double stretching_sweep(const VectorField& u, const VectorField& omega, double nu,
                          VectorField* rhs, double* f6) const;
  /// D1 offsets (in values) and weights of the x-interior of row (j, k), per axis.
  void row_tables(int j, int k, std::ptrdiff_t (&o)[3][5], double (&w)[3][5]) const;
  Grid grid_;
  std::array<bool, 3> periodic_;
  std::array<Axis, 3> ax_;
  std::array<std::size_t, 3> stride_;
};

}  // namespace flapsim::vpm
