// Sampling of VpmSolver (solver.hpp): velocity and velocity gradient at points (M2P of the
// nodal wake and, with Include::All, bound velocity; the free stream added to the velocity).
#include <array>
#include <vector>

#include "flapsim/vpm/kernels.hpp"
#include "flapsim/vpm/solver_impl.hpp"

namespace flapsim::vpm {

void VpmSolver::sample_velocity(const std::vector<Vec3>& x_D, std::vector<Vec3>& u_D,
                                Include include) {
  Impl& m = *impl_;
  for (const Vec3& x : x_D) m.check_inside(x, "sample_velocity");
  m.ensure_wake();
  const bool with_bound = include == Include::All && m.has_bound;
  if (with_bound) m.ensure_bound();
  ScopedTime st_(m.times.sampling);
  const std::size_t n = x_D.size();
  std::array<std::vector<double>, 3> xs;
  for (int a = 0; a < 3; ++a) {
    xs[a].resize(n);
    for (std::size_t i = 0; i < n; ++i) xs[a][i] = x_D[i][a];
  }
  std::vector<double> o(6 * n);
  std::vector<const double*> f{m.u_w.c[0].data(), m.u_w.c[1].data(), m.u_w.c[2].data()};
  std::vector<double*> out{o.data(), o.data() + n, o.data() + 2 * n};
  if (with_bound) {
    for (int c = 0; c < 3; ++c) f.push_back(m.u_b.c[c].data());
    for (int c = 0; c < 3; ++c) out.push_back(o.data() + (3 + c) * n);
  }
  m.interp.m2p(f, {xs[0].data(), xs[1].data(), xs[2].data()}, n, out);
  u_D.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c)
      u_D[i][c] = m.opt.u_inf[c] + o[c * n + i] + (with_bound ? o[(3 + c) * n + i] : 0.0);
}

void VpmSolver::sample_velocity_gradient(const std::vector<Vec3>& x_D, std::vector<Mat3>& grad_D,
                                         Include include) {
  Impl& m = *impl_;
  for (const Vec3& x : x_D) m.check_inside(x, "sample_velocity_gradient");
  m.ensure_wake();
  const bool with_bound = include == Include::All && m.has_bound;
  if (with_bound) m.ensure_bound();
  ScopedTime st_(m.times.sampling);
  const Grid& g = m.opt.grid;
  const int ms = kernel_support(m.opt.kernel);
  grad_D.assign(x_D.size(), Mat3::Zero());
  const long long n = static_cast<long long>(x_D.size());
#pragma omp parallel for schedule(static)
  for (long long q = 0; q < n; ++q) {
    Stencil1 s[3];
    for (int a = 0; a < 3; ++a) s[a] = stencil1(m.opt.kernel, (x_D[q][a] - g.origin[a]) / g.h);
    Mat3 G = Mat3::Zero();
    for (int kk = 0; kk < ms; ++kk)
      for (int jj = 0; jj < ms; ++jj)
        for (int ii = 0; ii < ms; ++ii) {
          int idx[3] = {s[0].i0 + ii, s[1].i0 + jj, s[2].i0 + kk};
          for (int a = 0; a < 3; ++a)
            if (m.periodic[a]) idx[a] = ((idx[a] % g.n[a]) + g.n[a]) % g.n[a];
          const double w = s[0].w[ii] * s[1].w[jj] * s[2].w[kk];
          G += w * m.st.gradient_at(m.u_w, idx[0], idx[1], idx[2]);
          if (with_bound) G += w * m.st.gradient_at(m.u_b, idx[0], idx[1], idx[2]);
        }
    grad_D[q] = G;
  }
}

}  // namespace flapsim::vpm
