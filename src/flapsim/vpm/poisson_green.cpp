// The folded Green's spectra of PoissonSolver (poisson.hpp, poisson_impl.hpp): the regularised
// Green's function and its gradient (green.hpp) sampled in real space, then even and odd
// transforms along the unbounded axes.
#include <fftw3.h>
#include <omp.h>

#include <cmath>
#include <mutex>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/green.hpp"
#include "flapsim/vpm/poisson_impl.hpp"

namespace flapsim::vpm {

// Real-space Green's function and its gradient sampled on the folded index space (distance along
// unbounded axes, wavenumber along periodic ones), then cosine (even) / sine (odd) transforms
// along the unbounded axes give the folded spectra.
void PoissonSolver::Impl::build_green() {
  std::vector<double> G;                 // folded Green's spectrum (scale included), gidx
  std::array<std::vector<double>, 3> S;  // folded |d/dx_d G| spectra (scale included), gidx
  const double h = grid.h, eps = opt.eps_over_h * h;
  const int ord = order(opt.kernel);
  int du = 0;
  double weight = 1.0;  // quadrature weight h^du of the convolution along the unbounded axes
  for (int d = 0; d < 3; ++d)
    if (unb[d]) {
      ++du;
      weight *= h;
    }
  const double scale = weight / (double(M[0]) * M[1] * M[2]);
  const std::size_t nf = std::size_t(F[0]) * F[1] * F[2];
  G.assign(nf, 0.0);
  const bool grad_kernel = opt.curl == CurlMethod::GreenGradient;
  for (int d = 0; d < 3; ++d) S[d].assign(grad_kernel && unb[d] ? nf : 0, 0.0);
  auto kap = [&](int d, int f) { return 2.0 * kPi * f / (n[d] * h); };  // periodic wavenumber
#pragma omp parallel for schedule(static) num_threads(nthreads)
  for (int f2 = 0; f2 < F[2]; ++f2)
    for (int f1 = 0; f1 < F[1]; ++f1)
      for (int f0 = 0; f0 < F[0]; ++f0) {
        const int f[3] = {f0, f1, f2};
        double xs[3] = {0, 0, 0}, r2 = 0.0, k2 = 0.0;
        for (int d = 0; d < 3; ++d) {
          if (unb[d]) {
            xs[d] = f[d] * h;
            r2 += xs[d] * xs[d];
          } else {
            k2 += kap(d, f[d]) * kap(d, f[d]);
          }
        }
        const double r = std::sqrt(r2);
        const GreenSample gs = regularised_green(du, r, std::sqrt(k2), eps, ord);
        const std::size_t id = gidx(f0, f1, f2);
        G[id] = gs.g * scale;
        for (int d = 0; d < 3; ++d)
          if (!S[d].empty()) S[d][id] = r > 0.0 ? xs[d] / r * gs.dg_dr * scale : 0.0;
      }
  // Transforms along the unbounded axes: REDFT00 (length M/2+1) is the DFT of the even extension
  // of length M; RODFT00 on entries 1..M/2-1 that of the odd one (F_m = -i Y_{m-1}).
  const std::array<int, 3> stride{1, F[0], F[0] * F[1]};
  auto transform = [&](std::vector<double>& a, int axis, bool odd) {
    int o1 = (axis + 1) % 3, o2 = (axis + 2) % 3;
    fftw_iodim dim{odd ? F[axis] - 2 : F[axis], stride[axis], stride[axis]};
    fftw_iodim hm[2] = {{F[o1], stride[o1], stride[o1]}, {F[o2], stride[o2], stride[o2]}};
    if (dim.n < 1) return;
    fftw_r2r_kind kind = odd ? FFTW_RODFT00 : FFTW_REDFT00;
    double* p = a.data() + (odd ? stride[axis] : 0);
    fftw_plan plan;
    {
      std::lock_guard<std::mutex> lock(fftw_mutex());
      fftw_plan_with_nthreads(1);
      plan = fftw_plan_guru_r2r(1, &dim, 2, hm, p, p, &kind, FFTW_ESTIMATE);
    }
    FLAPSIM_CHECK(plan, "PoissonSolver: FFTW r2r planning failed");
    fftw_execute(plan);
    {
      std::lock_guard<std::mutex> lock(fftw_mutex());
      fftw_destroy_plan(plan);
    }
  };
  for (int d = 0; d < 3; ++d)
    if (unb[d]) transform(G, d, false);
  for (int c = 0; c < 3; ++c) {
    if (S[c].empty()) continue;
    for (int d = 0; d < 3; ++d)
      if (unb[d]) transform(S[c], d, d == c);
    // F = i sgn(m) S with S = -Y; the folded entries m = 0 and m = M/2 are zero (odd).
    for (double& v : S[c]) v = -v;
    for (int f2 = 0; f2 < F[2]; ++f2)
      for (int f1 = 0; f1 < F[1]; ++f1)
        for (int f0 = 0; f0 < F[0]; ++f0) {
          const int f[3] = {f0, f1, f2};
          if (f[c] == 0 || f[c] == F[c] - 1) S[c][gidx(f0, f1, f2)] = 0.0;
        }
  }
  // Remaining gradient spectra: i k G along periodic axes (and along all axes for the
  // Spectral curl), k the wavenumber of the (padded) axis.
  for (int c = 0; c < 3; ++c) {
    if (!S[c].empty()) continue;
    S[c].assign(nf, 0.0);
    const double dk = 2.0 * kPi / (M[c] * h);
    for (int f2 = 0; f2 < F[2]; ++f2)
      for (int f1 = 0; f1 < F[1]; ++f1)
        for (int f0 = 0; f0 < F[0]; ++f0) {
          const int f[3] = {f0, f1, f2};
          const std::size_t id = gidx(f0, f1, f2);
          S[c][id] = dk * f[c] * G[id];
        }
  }
  Gz.resize(nf);
  Sz.resize(3 * nf);
  for (int f2 = 0; f2 < F[2]; ++f2)
    for (int f1 = 0; f1 < F[1]; ++f1)
      for (int f0 = 0; f0 < F[0]; ++f0) {
        const std::size_t id = gidx(f0, f1, f2), iz = zidx(f0, f1, f2);
        Gz[iz] = G[id];
        for (int c = 0; c < 3; ++c) Sz[3 * iz + c] = S[c][id];
      }
}

}  // namespace flapsim::vpm
