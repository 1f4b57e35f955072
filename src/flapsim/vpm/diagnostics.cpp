#include "flapsim/vpm/diagnostics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace flapsim::vpm {

void field_diagnostics(const Grid& grid, const Stencils& st, const VectorField& omega,
                       const VectorField& u, bool fully_unbounded, Diagnostics& d) {
  const int n0 = grid.n[0], n1 = grid.n[1], n2 = grid.n[2];
  constexpr int kSums = 11;  // Omega(3) I(3) A(3) Z E
  std::vector<std::array<double, kSums>> slab(n2);
  std::vector<double> slab_max(n2, 0.0);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k) {
    std::array<double, kSums> s{};
    double mx = 0.0;
    for (int j = 0; j < n1; ++j) {
      for (int i = 0; i < n0; ++i) {
        const std::size_t id = grid.index(i, j, k);
        const Vec3 w(omega.c[0][id], omega.c[1][id], omega.c[2][id]);
        const Vec3 x = grid.node(i, j, k);
        const Vec3 uu(u.c[0][id], u.c[1][id], u.c[2][id]);
        const Vec3 xw = x.cross(w);
        const Vec3 xxw = x.cross(xw);
        for (int a = 0; a < 3; ++a) {
          s[a] += w[a];
          s[3 + a] += 0.5 * xw[a];
          s[6 + a] += xxw[a] / 3.0;
        }
        const double w2 = w.squaredNorm();
        s[9] += w2;
        s[10] += fully_unbounded ? uu.dot(xw) : 0.5 * uu.squaredNorm();
        mx = std::max(mx, w2);
      }
    }
    slab[k] = s;
    slab_max[k] = mx;
  }
  std::array<double, kSums> tot{};
  double mx = 0.0;
  for (int k = 0; k < n2; ++k) {
    for (int q = 0; q < kSums; ++q) tot[q] += slab[k][q];
    mx = std::max(mx, slab_max[k]);
  }
  const double dv = grid.h * grid.h * grid.h;
  for (int a = 0; a < 3; ++a) {
    d.total_vorticity[a] = tot[a] * dv;
    d.linear_impulse[a] = tot[3 + a] * dv;
    d.angular_impulse[a] = tot[6 + a] * dv;
  }
  d.enstrophy = tot[9] * dv;
  d.kinetic_energy = tot[10] * dv;
  d.max_vorticity = std::sqrt(mx);
  d.max_div_vorticity = st.max_divergence(omega);
}

}  // namespace flapsim::vpm
