#include "flapsim/vpm/reproject.hpp"

namespace flapsim::vpm {

void reproject_curl(PoissonSolver& poisson, const Stencils& st, VectorField& omega, int iterations,
                    VectorField& A, VectorField& r, VectorField& ur) {
  const std::size_t N = st.grid().size();
  for (auto* f : {&A, &r, &ur})
    for (auto& c : f->c) c.resize(N);
  poisson.velocity(omega, A);
  for (int it = 0; it < iterations; ++it) {
    st.curl(A, r);
    for (int c = 0; c < 3; ++c) {
      const long long n = static_cast<long long>(N);
      double* rc = r.c[c].data();
      const double* wc = omega.c[c].data();
#pragma omp parallel for schedule(static)
      for (long long i = 0; i < n; ++i) rc[i] = wc[i] - rc[i];
    }
    poisson.velocity(r, ur);
    for (int c = 0; c < 3; ++c) {
      const long long n = static_cast<long long>(N);
      double* ac = A.c[c].data();
      const double* uc = ur.c[c].data();
#pragma omp parallel for schedule(static)
      for (long long i = 0; i < n; ++i) ac[i] += uc[i];
    }
  }
  st.curl(A, omega);
}

void reproject_gradient(PoissonSolver& poisson, const Stencils& st, VectorField& omega,
                        ScalarField& div, ScalarField& phi) {
  st.divergence(omega, div);
  phi.v.resize(div.v.size());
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
