// Re-centring of VpmSolver (solver.hpp): the grid moves by whole cells under the particles, so a
// domain of fixed size can follow a body that drifts through the frame D (a bird flying slower
// or faster than the frame's speed U0).
//
// Why whole cells: after remeshing the particles sit on the nodes; moving the origin by an
// integer number of cells keeps them on nodes of the new grid (their positions are re-snapped
// to the new nodes, a change of round-off size), so the P2M of the next step sees the same
// vorticity at the same points and nothing is interpolated. The free-space Poisson solution
// at a point depends only on the vorticity, not on where the box is, so the velocity of the
// shifted grid is that of the old one at the common points, minus the part induced by the
// particles that fell outside (removed, and counted with those lost at the grid's edges).
#include <cmath>
#include <stdexcept>
#include <string>

#include "flapsim/vpm/solver_impl.hpp"

namespace flapsim::vpm {

Vec3 VpmSolver::Impl::shift_grid(const std::array<int, 3>& cells) {
  for (int a = 0; a < 3; ++a)
    if (cells[a] != 0 && periodic[a])
      throw std::invalid_argument("VpmSolver::shift_grid: axis " + std::to_string(a) +
                                  " is periodic (only unbounded axes move)");
  if (cells[0] == 0 && cells[1] == 0 && cells[2] == 0) return Vec3::Zero();
  Grid g = opt.grid;
  for (int a = 0; a < 3; ++a) g.origin[a] += g.h * cells[a];
  opt.grid = g;
  interp = Interpolator(g, periodic, opt.kernel);
  st = Stencils(g, periodic);

  // Keep the particles whose kernel support lies inside the new grid; on nodes, re-snap them
  // (those stay the prefix of the particles on nodes, solver_impl.hpp).
  const std::size_t np = p.size(), n_on = std::min(n_on_nodes, np);
  std::size_t w_on = 0;
  const std::size_t n0 = std::size_t(g.n[0]), n01 = n0 * std::size_t(g.n[1]);
  Vec3 removed = Vec3::Zero();
  std::size_t w = 0;
  for (std::size_t q = 0; q < np; ++q) {
    std::array<double, 3> x{p.x[0][q], p.x[1][q], p.x[2][q]};
    long ijk[3] = {0, 0, 0};
    const bool on = q < n_on;
    if (on) {
      const std::size_t id = node_of[q];
      const long old[3] = {long(id % n0), long((id / n0) % std::size_t(g.n[1])), long(id / n01)};
      for (int a = 0; a < 3; ++a) {
        ijk[a] = old[a] - cells[a];
        x[a] = g.origin[a] + g.h * double(ijk[a]);
      }
    }
    if (!interp.inside(x)) {
      removed += Vec3(p.alpha[0][q], p.alpha[1][q], p.alpha[2][q]);
      continue;
    }
    for (int a = 0; a < 3; ++a) {
      p.x[a][w] = x[a];
      p.alpha[a][w] = p.alpha[a][q];
    }
    p.vol[w] = p.vol[q];
    if (on) {
      node_of[w] = g.index(int(ijk[0]), int(ijk[1]), int(ijk[2]));
      ++w_on;
    }
    ++w;
  }
  p.resize(w);
  n_on_nodes = w_on;
  node_of.resize(w_on);
  omega_is_prefix = false;  // omega_w is the old grid's
  tot_lost += removed;
  // The nodal fields belong to the old grid: recomputed on first use. The bound vorticity is
  // forgotten (set it again before the next step).
  has_bound = false;
  bound_valid = false;
  invalidate();
  return removed;
}

}  // namespace flapsim::vpm
