// After advection (VpmSolver::step, solver_step.cpp): the outflow zone's damping
// (options.outflow: alpha_p *= f(x_p) and the closure grad f x u on the zone's nodes), the
// periodic wrap and the removal of particles whose kernel support leaves an unbounded edge.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"
#include "flapsim/vpm/solver_impl.hpp"

namespace flapsim::vpm {

void VpmSolver::Impl::post_advection(double dt, Diagnostics& d) {
  const std::size_t np = p.size();
  const Grid& g = opt.grid;
  if (opt.outflow.enabled && opt.outflow.rate > 0) {
    ScopedTime st_(times.outflow);
    const double x_end = g.origin[0] + opt.outflow.length;
    Vec3 removed = Vec3::Zero();
    for (std::size_t q = 0; q < np; ++q) {
      const double depth = (x_end - p.x[0][q]) / opt.outflow.length;
      if (depth <= 0) continue;
      const double dd = std::min(depth, 1.0);
      const double s = std::sin(0.5 * kPi * dd);
      const double f = std::exp(-dt * opt.outflow.rate * s * s);
      for (int c = 0; c < 3; ++c) {
        removed[c] += (1.0 - f) * p.alpha[c][q];
        p.alpha[c][q] *= f;
      }
    }
    d.outflow_removed = removed;
    tot_outflow += removed;
  }
  // Periodic wrap; deletion of particles whose support leaves an unbounded edge. A parallel
  // pass wraps and flags; the (serial, order-keeping) compaction runs only if some left.
  ScopedTime st_(times.edges);
  const long long n = static_cast<long long>(np);
  keep.resize(np);
  bool finite = true;
  long long left = 0;
#pragma omp parallel for schedule(static) reduction(&& : finite) reduction(+ : left)
  for (long long q = 0; q < n; ++q) {
    if (!std::isfinite(p.x[0][q] + p.x[1][q] + p.x[2][q] + p.alpha[0][q] + p.alpha[1][q] +
                       p.alpha[2][q]))
      finite = false;
    std::array<double, 3> x{p.x[0][q], p.x[1][q], p.x[2][q]};
    for (int a = 0; a < 3; ++a) {
      x[a] = interp.wrap(a, x[a]);
      p.x[a][q] = x[a];
    }
    keep[q] = interp.inside(x);
    if (!keep[q]) ++left;
  }
  if (!finite) throw RunError(nstep, "particles", "non-finite position or strength");
  std::size_t w = np;
  Vec3 lost = Vec3::Zero();
  if (left > 0) {
    w = 0;
    for (std::size_t q = 0; q < np; ++q) {
      if (!keep[q]) {
        for (int c = 0; c < 3; ++c) lost[c] += p.alpha[c][q];
        continue;
      }
      for (int a = 0; a < 3; ++a) {
        p.x[a][w] = p.x[a][q];
        p.alpha[a][w] = p.alpha[a][q];
      }
      p.vol[w] = p.vol[q];
      ++w;
    }
  }
  if (w != np) p.resize(w);
  d.boundary_lost = lost;
  tot_lost += lost;
}

// The particle damping alpha_p *= f(x_p) of the outflow zone makes omega non-solenoidal
// (div(f omega) = grad f . omega), and the next reprojection then re-closes the cut vortex
// lines with a global correction (vorticity of the opposite sign spread over the grid).
// Damping the velocity instead, omega <- curl(f u) = f omega + grad f x u, keeps
// div omega = f div omega + grad f . (omega - curl u) ~ 0, with a closure term grad f x u that
// lives in the zone only. Here it is added to the nodal vorticity (u: the last stage's
// velocity with the free stream; grad f = df/dx e_x), and, without a remesh this step, as
// particles at the nodes. It counts (negatively) in the outflow-removed vorticity.
void VpmSolver::Impl::outflow_closure(double dt, bool remeshing, Diagnostics& d) {
  ScopedTime st_(times.outflow);
  const Grid& g = opt.grid;
  const double L = opt.outflow.length, x_end = g.origin[0] + L;
  const double dv = g.h * g.h * g.h;
  const int n0 = g.n[0], n1 = g.n[1], n2 = g.n[2];
  int i_end = 0;  // nodes i < i_end lie inside the zone
  while (i_end < n0 && g.origin[0] + g.h * i_end < x_end) ++i_end;
  std::vector<double> dfdx(i_end, 0.0);
  for (int i = 0; i < i_end; ++i) {
    const double depth = std::min((x_end - (g.origin[0] + g.h * i)) / L, 1.0);
    const double sn = std::sin(0.5 * kPi * depth);
    const double f = std::exp(-dt * opt.outflow.rate * sn * sn);
    dfdx[i] = f * dt * opt.outflow.rate * (0.5 * kPi / L) * std::sin(kPi * depth);
  }
  const double uy = opt.u_inf[1], uz = opt.u_inf[2];
  std::vector<std::array<double, 3>> slab(n2, {0, 0, 0});
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k) {
    std::array<double, 3> acc{0, 0, 0};
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < i_end; ++i) {
        const std::size_t id = g.index(i, j, k);
        // grad f x u = (0, -df/dx u_z, df/dx u_y)
        const double cy = -dfdx[i] * (u_w.c[2][id] + uz), cz = dfdx[i] * (u_w.c[1][id] + uy);
        omega_w.c[1][id] += cy;
        omega_w.c[2][id] += cz;
        acc[1] += cy * dv;
        acc[2] += cz * dv;
      }
    slab[k] = acc;
  }
  Vec3 added = Vec3::Zero();
  for (int k = 0; k < n2; ++k)
    for (int c = 0; c < 3; ++c) added[c] += slab[k][c];
  if (!remeshing) {
    for (int k = 0; k < n2; ++k)
      for (int j = 0; j < n1; ++j)
        for (int i = 0; i < i_end; ++i) {
          const std::size_t id = g.index(i, j, k);
          const double cy = -dfdx[i] * (u_w.c[2][id] + uz), cz = dfdx[i] * (u_w.c[1][id] + uy);
          if (cy == 0.0 && cz == 0.0) continue;
          const Vec3 x = g.node(i, j, k);
          p.push({x[0], x[1], x[2]}, {0.0, cy * dv, cz * dv}, dv);
        }
    n_on_nodes = 0;  // (no remeshing this step: the particles have moved anyway)
    omega_is_prefix = false;
  }
  d.outflow_removed -= added;
  tot_outflow -= added;
}

}  // namespace flapsim::vpm
