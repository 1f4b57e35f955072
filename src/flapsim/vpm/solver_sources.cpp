// Vorticity sources of VpmSolver (solver.hpp): free particles (point or Gaussian-spread),
// nodal vorticity fields, and the bound vorticity of the immersed lifting lines.
#include <cmath>
#include <utility>
#include <vector>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/solver_impl.hpp"

namespace flapsim::vpm {

// Adds the Gaussian-spread (eps > 0) or kernel-interpolated (eps = 0) strengths to acc (1/s).
void VpmSolver::Impl::deposit(const std::vector<Vec3>& x, const std::vector<Vec3>& alpha,
                              double eps, VectorField& acc) {
  FLAPSIM_CHECK(x.size() == alpha.size(), "one strength per point");
  FLAPSIM_CHECK(eps >= 0 && std::isfinite(eps), "smoothing must be >= 0");
  const Grid& g = opt.grid;
  for (const Vec3& xi : x) check_inside(xi, "vorticity source");
  if (eps == 0.0) {
    Particles& q = source_scratch;
    q.clear();
    for (std::size_t i = 0; i < x.size(); ++i)
      q.push({x[i][0], x[i][1], x[i][2]}, {alpha[i][0], alpha[i][1], alpha[i][2]}, g.h * g.h * g.h);
    interp.p2m(q, acc, true);
    return;
  }
  const double inv_h3 = 1.0 / (g.h * g.h * g.h);
  const double rc = 3.0 * eps;
  std::vector<std::pair<std::size_t, double>>& nodes = source_nodes;
  for (std::size_t q = 0; q < x.size(); ++q) {
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = static_cast<int>(std::ceil((x[q][a] - rc - g.origin[a]) / g.h));
      hi[a] = static_cast<int>(std::floor((x[q][a] + rc - g.origin[a]) / g.h));
      if (!periodic[a]) {
        lo[a] = std::max(lo[a], 0);
        hi[a] = std::min(hi[a], g.n[a] - 1);
      }
    }
    nodes.clear();
    double wsum = 0.0;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const Vec3 d = g.origin + g.h * Vec3(i, j, k) - x[q];
          const double r2 = d.squaredNorm();
          if (r2 > rc * rc) continue;
          const double w = std::exp(-r2 / (eps * eps));
          auto wrap = [](int v, int n) { return ((v % n) + n) % n; };
          const int ii = periodic[0] ? wrap(i, g.n[0]) : i;
          const int jj = periodic[1] ? wrap(j, g.n[1]) : j;
          const int kk = periodic[2] ? wrap(k, g.n[2]) : k;
          nodes.emplace_back(g.index(ii, jj, kk), w);
          wsum += w;
        }
    if (wsum <= 0) continue;
    for (const auto& [id, w] : nodes)
      for (int c = 0; c < 3; ++c) acc.c[c][id] += alpha[q][c] * w / wsum * inv_h3;
  }
}

void VpmSolver::add_particles(const std::vector<Vec3>& x_D, const std::vector<Vec3>& alpha,
                              double smoothing) {
  Impl& m = *impl_;
  ScopedTime st_(m.times.sources);
  FLAPSIM_CHECK(x_D.size() == alpha.size(), "add_particles: one strength per point");
  const Grid& g = m.opt.grid;
  // The new particles come after the others: those on nodes stay the prefix (solver_impl.hpp).
  if (smoothing == 0.0) {
    for (const Vec3& x : x_D) m.check_inside(x, "add_particles");
    for (std::size_t i = 0; i < x_D.size(); ++i)
      m.p.push({x_D[i][0], x_D[i][1], x_D[i][2]}, {alpha[i][0], alpha[i][1], alpha[i][2]},
               g.h * g.h * g.h);
  } else {
    VectorField acc = make_vector_field(g);
    m.deposit(x_D, alpha, smoothing, acc);
    const double dv = g.h * g.h * g.h;
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          const std::size_t id = g.index(i, j, k);
          if (acc.c[0][id] == 0 && acc.c[1][id] == 0 && acc.c[2][id] == 0) continue;
          const Vec3 x = g.node(i, j, k);
          m.p.push({x[0], x[1], x[2]}, {acc.c[0][id] * dv, acc.c[1][id] * dv, acc.c[2][id] * dv},
                   dv);
        }
  }
  m.invalidate();
}

void VpmSolver::add_vorticity_field(const VectorField& omega) {
  Impl& m = *impl_;
  const Grid& g = m.opt.grid;
  for (int c = 0; c < 3; ++c)
    FLAPSIM_CHECK(omega.c[c].size() == g.size(), "add_vorticity_field: field size != grid size");
  // Add to the current nodal vorticity so that existing particles are merged (a remesh).
  ScopedTime st_(m.times.sources);
  m.interp.p2m(m.p, m.omega_w);
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < g.size(); ++i) m.omega_w.c[c][i] += omega.c[c][i];
  Vec3 dropped = Vec3::Zero();
  double dabs = 0.0;
  m.particles_from_grid(m.omega_w, m.opt.drop_threshold, dropped, dabs);
  m.tot_dropped += dropped;
  m.invalidate();
}

void VpmSolver::set_bound_vorticity(const std::vector<Vec3>& x_D, const std::vector<Vec3>& alpha,
                                    double smoothing) {
  Impl& m = *impl_;
  ScopedTime st_(m.times.sources);
  for (auto& c : m.omega_b.c) c.assign(m.opt.grid.size(), 0.0);  // (keeps its storage)
  m.deposit(x_D, alpha, smoothing, m.omega_b);
  m.has_bound = true;
  m.bound_valid = false;
}

void VpmSolver::clear_bound_vorticity() {
  impl_->has_bound = false;
  impl_->bound_valid = false;
}

}  // namespace flapsim::vpm
