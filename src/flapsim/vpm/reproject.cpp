#include "flapsim/vpm/reproject.hpp"

namespace flapsim::vpm {

void reproject_curl(PoissonSolver& poisson, const Stencils& st, VectorField& omega,
                    VectorField& u_scratch) {
  poisson.velocity(omega, u_scratch);
  st.curl(u_scratch, omega);
}

void reproject_gradient(PoissonSolver& poisson, const Stencils& st, VectorField& omega,
                        ScalarField& div, ScalarField& phi) {
  st.divergence(omega, div);
  poisson.scalar(div, phi);
  const Grid& g = st.grid();
  // grad_h phi with the D1 stencils (row 0 of the gradient of (phi, phi, phi)); allocates, as
  // this variant is only for comparison.
  VectorField tmp;
  for (auto& c : tmp.c) c = phi.v;
  const int n0 = g.n[0], n1 = g.n[1], n2 = g.n[2];
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        const Mat3 G = st.gradient_at(tmp, i, j, k);  // row 0: d phi / d x_c
        const std::size_t id = g.index(i, j, k);
        for (int c = 0; c < 3; ++c) omega.c[c][id] -= G(0, c);
      }
}

}  // namespace flapsim::vpm
