// Remeshing of VpmSolver (solver.hpp): the particles are replaced by one per grid node of the
// nodal vorticity (dropping weak nodes), optionally after the reprojection of that vorticity
// to a solenoidal field (reproject.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "flapsim/vpm/reproject.hpp"
#include "flapsim/vpm/solver_impl.hpp"

namespace flapsim::vpm {

// Replaces the particles by one per node of omega (alpha = omega h^3), dropping nodes with
// |omega| <= threshold * max|omega| (and zero nodes); dropped nodes are zeroed in omega.
void VpmSolver::Impl::particles_from_grid(VectorField& omega, double threshold, Vec3& dropped,
                                          double& dropped_abs) {
  const Grid& g = opt.grid;
  const int n0 = g.n[0], n1 = g.n[1], n2 = g.n[2];
  const double dv = g.h * g.h * g.h;
  std::vector<double> smax(n2, 0.0);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k) {
    double m = 0.0;
    const std::size_t b = g.index(0, 0, k), e = b + std::size_t(n0) * n1;
    for (std::size_t id = b; id < e; ++id) {
      const double w2 = omega.c[0][id] * omega.c[0][id] + omega.c[1][id] * omega.c[1][id] +
                        omega.c[2][id] * omega.c[2][id];
      m = std::max(m, w2);
    }
    smax[k] = m;
  }
  double m2 = 0.0;
  for (double v : smax) m2 = std::max(m2, v);
  const double thr2 = threshold * threshold * m2;
  std::vector<std::size_t> count(n2 + 1, 0);
  std::vector<std::array<double, 4>> sdrop(n2, {0, 0, 0, 0});
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k) {
    std::size_t c = 0;
    const std::size_t b = g.index(0, 0, k), e = b + std::size_t(n0) * n1;
    for (std::size_t id = b; id < e; ++id) {
      const double w2 = omega.c[0][id] * omega.c[0][id] + omega.c[1][id] * omega.c[1][id] +
                        omega.c[2][id] * omega.c[2][id];
      if (w2 > thr2 && w2 > 0) ++c;
    }
    count[k + 1] = c;
  }
  for (int k = 0; k < n2; ++k) count[k + 1] += count[k];
  p.resize(count[n2]);
  node_of.resize(count[n2]);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k) {
    std::size_t q = count[k];
    std::array<double, 4> dr{0, 0, 0, 0};
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        const std::size_t id = g.index(i, j, k);
        const double w0 = omega.c[0][id], w1 = omega.c[1][id], w2c = omega.c[2][id];
        const double w2 = w0 * w0 + w1 * w1 + w2c * w2c;
        if (w2 > thr2 && w2 > 0) {
          p.x[0][q] = g.origin[0] + g.h * i;
          p.x[1][q] = g.origin[1] + g.h * j;
          p.x[2][q] = g.origin[2] + g.h * k;
          p.alpha[0][q] = w0 * dv;
          p.alpha[1][q] = w1 * dv;
          p.alpha[2][q] = w2c * dv;
          p.vol[q] = dv;
          node_of[q] = id;
          ++q;
        } else if (w2 > 0) {
          dr[0] += w0 * dv;
          dr[1] += w1 * dv;
          dr[2] += w2c * dv;
          dr[3] += std::sqrt(w2) * dv;
          omega.c[0][id] = omega.c[1][id] = omega.c[2][id] = 0.0;
        }
      }
    sdrop[k] = dr;
  }
  for (int k = 0; k < n2; ++k) {
    for (int c = 0; c < 3; ++c) dropped[c] += sdrop[k][c];
    dropped_abs += sdrop[k][3];
  }
  n_on_nodes = p.size();
  omega_is_prefix = &omega == &omega_w;
}

void VpmSolver::Impl::reproject(VectorField& w) {
  if (opt.reprojection == ReprojectionMethod::Curl) {
    reproject_curl(poisson, st, w, opt.reproject_iterations, u_w, rhs, omega_sum);
  } else {
    reproject_gradient(poisson, st, w, div_scratch, phi_scratch);
  }
}

void VpmSolver::reproject_now() {
  Impl& m = *impl_;
  ScopedTime st_(m.times.reproject);
  m.interp.p2m(m.p, m.omega_w);
  m.reproject(m.omega_w);
  Vec3 dropped = Vec3::Zero();
  double dabs = 0.0;
  m.particles_from_grid(m.omega_w, m.opt.drop_threshold, dropped, dabs);
  m.tot_dropped += dropped;
  m.invalidate();
}

}  // namespace flapsim::vpm
