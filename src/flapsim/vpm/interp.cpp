#include "flapsim/vpm/interp.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/interp_loops.hpp"
#include "flapsim/vpm/interp_stencil.hpp"

// The hot particle <-> mesh loops below are compiled twice, for AVX2 and for baseline x86-64
// (the project builds without -march), and the loader picks the one the CPU runs. AVX2 without
// FMA: the same IEEE operations in the same order, so both clones give the same bits.
#if defined(__GNUC__) && defined(__x86_64__)
#define FLAPSIM_VPM_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define FLAPSIM_VPM_SIMD_CLONES
#endif

namespace flapsim::vpm {

namespace {

// P2M scatter of the particles, block by block in the z-block order `order` (block_start:
// CSR offsets of the nblocks blocks; order = nullptr: the particles are in block order already);
// phased: even blocks then odd blocks in parallel.
FLAPSIM_VPM_SIMD_CLONES
void p2m_scatter(const Grid& g, const std::array<bool, 3>& periodic, Kernel kernel,
                 const Particles& p, const std::size_t* order, const std::size_t* block_start,
                 int nblocks, bool phased, double inv_h3, const Scatter3& t) {
  const int m = kernel_support(kernel);
  auto scatter_block = [&](int b) __attribute__((always_inline)) {  // inlined into each clone
    PointStencil<4> ps4;
    PointStencil<6> ps6;
    for (std::size_t r = block_start[b]; r < block_start[b + 1]; ++r) {
      const std::size_t q = order ? order[r] : r;
      const double a0 = p.alpha[0][q] * inv_h3, a1 = p.alpha[1][q] * inv_h3,
                   a2 = p.alpha[2][q] * inv_h3;
      const double sg[3] = {(p.x[0][q] - g.origin[0]) / g.h, (p.x[1][q] - g.origin[1]) / g.h,
                            (p.x[2][q] - g.origin[2]) / g.h};
      const double av[3] = {a0, a1, a2};
      if (m == 4 && ps4.set(kernel, g, sg)) {
        scatter_interior<4>(ps4, t, av);
        continue;
      }
      if (m == 6 && ps6.set(kernel, g, sg)) {
        scatter_interior<6>(ps6, t, av);
        continue;
      }
      // (near an edge: wrapped or clipped; indices straight into the padded target)
      const EdgeStencil es(kernel, g, periodic, m, p.x[0][q], p.x[1][q], p.x[2][q]);
      if (m == 4)
        scatter_edge<4>(es, t, av);
      else
        scatter_edge<6>(es, t, av);
    }
  };

  if (!phased) {
    for (int b = 0; b < nblocks; ++b) scatter_block(b);
    return;
  }
  for (int parity = 0; parity < 2; ++parity) {
    const int count = (nblocks - parity + 1) / 2;
#pragma omp parallel for schedule(dynamic, 1)
    for (int t = 0; t < count; ++t) scatter_block(parity + 2 * t);
  }
}

FLAPSIM_VPM_SIMD_CLONES
void m2p_interleaved_run(const Grid& g, const std::array<bool, 3>& periodic, Kernel kernel,
                         const double* f, int nf, const std::array<const double*, 3>& x,
                         std::size_t npoints, double* const* out) {
  const int m = kernel_support(kernel);
  const int m3 = m * m * m;
  const long long np = static_cast<long long>(npoints);
  const RowOffsets<4> rows4(g);
  const RowOffsets<6> rows6(g);
  const std::size_t snf = std::size_t(nf);
#pragma omp parallel for schedule(static)
  for (long long q = 0; q < np; ++q) {
    const double sg[3] = {(x[0][q] - g.origin[0]) / g.h, (x[1][q] - g.origin[1]) / g.h,
                          (x[2][q] - g.origin[2]) / g.h};
    double acc[16];
    bool done = false;
    if (m == 4) {
      PointStencil<4> ps;
      if ((done = ps.set(kernel, g, sg))) {
        if (nf == 6)
          gather_interleaved<4, 6>(ps, rows4, f, nf, acc);
        else
          gather_interleaved<4, 0>(ps, rows4, f, nf, acc);
      }
    } else {
      PointStencil<6> ps;
      if ((done = ps.set(kernel, g, sg))) gather_interleaved<6, 0>(ps, rows6, f, nf, acc);
    }
    if (!done && nf == 6) {  // (the stage M2P near an edge)
      const EdgeStencil es(kernel, g, periodic, m, x[0][q], x[1][q], x[2][q]);
      if (m == 4)
        gather_edge6<4>(es, g, f, acc);
      else
        gather_edge6<6>(es, g, f, acc);
    } else if (!done) {
      double w[216];
      std::size_t id[216];
      if (m == 4)
        point_stencil<4>(kernel, g, periodic, x[0][q], x[1][q], x[2][q], w, id);
      else
        point_stencil<6>(kernel, g, periodic, x[0][q], x[1][q], x[2][q], w, id);
      for (int c = 0; c < nf; ++c) acc[c] = 0.0;
      for (int t = 0; t < m3; ++t)
        for (int c = 0; c < nf; ++c) acc[c] += w[t] * f[snf * id[t] + std::size_t(c)];
    }
    for (int c = 0; c < nf; ++c) out[c][q] = acc[c];
  }
}

FLAPSIM_VPM_SIMD_CLONES
void m2p_run(const Grid& g, const std::array<bool, 3>& periodic, Kernel kernel,
             const double* const* fields, int nf, const std::array<const double*, 3>& x,
             std::size_t npoints, double* const* out) {
  const int m = kernel_support(kernel);
  const int m3 = m * m * m;
  const long long np = static_cast<long long>(npoints);
  const RowOffsets<4> rows4(g);
  const RowOffsets<6> rows6(g);
  const double* const* fv = fields;
#pragma omp parallel for schedule(static)
  for (long long q = 0; q < np; ++q) {
    const double sg[3] = {(x[0][q] - g.origin[0]) / g.h, (x[1][q] - g.origin[1]) / g.h,
                          (x[2][q] - g.origin[2]) / g.h};
    double acc[16];
    bool done = false;
    if (m == 4) {
      PointStencil<4> ps;
      if ((done = ps.set(kernel, g, sg))) {
        if (nf == 6)
          gather_interior<4, 6>(ps, rows4, fv, nf, acc);
        else if (nf == 3)
          gather_interior<4, 3>(ps, rows4, fv, nf, acc);
        else
          gather_interior<4, 0>(ps, rows4, fv, nf, acc);
      }
    } else {
      PointStencil<6> ps;
      if ((done = ps.set(kernel, g, sg))) gather_interior<6, 0>(ps, rows6, fv, nf, acc);
    }
    if (done) {
      for (int f = 0; f < nf; ++f) out[f][q] = acc[f];
      continue;
    }
    double w[216];
    std::size_t id[216];
    if (m == 4)
      point_stencil<4>(kernel, g, periodic, x[0][q], x[1][q], x[2][q], w, id);
    else
      point_stencil<6>(kernel, g, periodic, x[0][q], x[1][q], x[2][q], w, id);
    for (int f = 0; f < nf; ++f) {
      const double* ff = fields[f];
      double a = 0.0;
      for (int t = 0; t < m3; ++t) a += w[t] * ff[id[t]];
      out[f][q] = a;
    }
  }
}

}  // namespace

Interpolator::Interpolator(const Grid& grid, std::array<bool, 3> periodic, Kernel kernel)
    : grid_(grid), periodic_(periodic), kernel_(kernel) {
  for (int a = 0; a < 3; ++a) FLAPSIM_CHECK(grid_.n[a] >= 1, "grid must have nodes on every axis");
  FLAPSIM_CHECK(grid_.h > 0, "grid spacing must be positive");
}

double Interpolator::wrap(int a, double xa) const {
  if (!periodic_[a]) return xa;
  const double L = grid_.n[a] * grid_.h;
  double s = std::fmod(xa - grid_.origin[a], L);
  if (s < 0) s += L;
  if (s >= L) s -= L;  // fmod round-off
  return grid_.origin[a] + s;
}

bool Interpolator::inside(const std::array<double, 3>& x) const {
  const int m = kernel_support(kernel_);
  const int half = m / 2;
  for (int a = 0; a < 3; ++a) {
    if (periodic_[a]) continue;
    const double s = (x[a] - grid_.origin[a]) / grid_.h;
    if (!std::isfinite(s)) return false;
    const double fl = std::floor(s);
    const double i0 = fl - (half - 1);
    if (i0 < 0 || i0 + m - 1 > grid_.n[a] - 1) return false;
  }
  return true;
}

void Interpolator::p2m(const Particles& p, VectorField& omega, bool accumulate) {
  const std::size_t nn = static_cast<std::size_t>(grid_.n[0]) * grid_.n[1] * grid_.n[2];
  for (int c = 0; c < 3; ++c)  // (without accumulate the unpack below overwrites every node)
    if (omega.c[c].size() != nn) omega.c[c].assign(nn, 0.0);
  const int m = kernel_support(kernel_);
  const int nz = grid_.n[2];
  const std::size_t np = p.size();
  const double inv_h3 = 1.0 / (grid_.h * grid_.h * grid_.h);

  // Counting sort of the particles by z block (stable: keeps the particle order in a block).
  const int nblocks = (nz + m - 1) / m;
  block_of_.resize(np);
  block_start_.assign(static_cast<std::size_t>(nblocks) + 1, 0);
  const long long npl = static_cast<long long>(np);
  // The slab of nodes the particles touch: y rows [jlo, jhi] of z planes [klo, khi] (whole
  // axes when periodic); only it is cleared and unpacked (a few bound-vorticity particles cost
  // a few rows, not the grid).
  const int n1 = grid_.n[1];
  int jlo = n1, jhi = -1, klo = nz, khi = -1;
#pragma omp parallel for schedule(static) reduction(min : jlo, klo) reduction(max : jhi, khi)
  for (long long q = 0; q < npl; ++q) {
    const double s = (p.x[2][q] - grid_.origin[2]) / grid_.h;
    int i0 = static_cast<int>(std::floor(s)) - (m / 2 - 1);
    const double sy = (p.x[1][q] - grid_.origin[1]) / grid_.h;
    const int j0 = static_cast<int>(std::floor(sy)) - (m / 2 - 1);
    jlo = std::min(jlo, j0);
    jhi = std::max(jhi, j0 + m - 1);
    klo = std::min(klo, i0);
    khi = std::max(khi, i0 + m - 1);
    if (periodic_[2]) {
      i0 %= nz;
      if (i0 < 0) i0 += nz;
    } else {
      i0 = std::clamp(i0, 0, nz - 1);
    }
    block_of_[q] = i0 / m;
  }
  if (periodic_[1] || np == 0) jlo = 0, jhi = n1 - 1;
  if (periodic_[2] || np == 0) klo = 0, khi = nz - 1;
  jlo = std::clamp(jlo, 0, n1 - 1), jhi = std::clamp(jhi, jlo, n1 - 1);
  klo = std::clamp(klo, 0, nz - 1), khi = std::clamp(khi, klo, nz - 1);
  const bool whole = jlo == 0 && jhi == n1 - 1 && klo == 0 && khi == nz - 1;
  // After remeshing the particles come in node order (z slowest), so usually they are sorted
  // already: then the blocks are ranges of the particle list and no permutation is needed.
  long long unsorted = 0;
#pragma omp parallel for schedule(static) reduction(+ : unsorted)
  for (long long q = 1; q < npl; ++q) unsorted += block_of_[q] < block_of_[q - 1] ? 1 : 0;
  const bool sorted = unsorted == 0;
  if (sorted) {
    for (int b = 0; b <= nblocks; ++b)
      block_start_[b] =
          std::size_t(std::lower_bound(block_of_.begin(), block_of_.end(), b) - block_of_.begin());
  } else {
    for (std::size_t q = 0; q < np; ++q) ++block_start_[static_cast<std::size_t>(block_of_[q]) + 1];
    for (int b = 0; b < nblocks; ++b) block_start_[b + 1] += block_start_[b];
    order_.resize(np);
    fill_.assign(block_start_.begin(), block_start_.end() - 1);
    for (std::size_t q = 0; q < np; ++q) order_[fill_[block_of_[q]]++] = q;
  }

  // Blocks of the same parity write disjoint z slabs (a block's particles write into it and the
  // next block), except through the periodic wrap when the blocks do not tile the period evenly:
  // then everything runs serially (still one fixed order).
  const bool phased = !(periodic_[2] && (nz % m != 0 || nblocks % 2 != 0)) && nblocks > 1;
  const std::size_t n0 = std::size_t(grid_.n[0]), n01 = n0 * std::size_t(grid_.n[1]);
  std::size_t plane = n01;
  if ((plane * sizeof(double)) % 4096 < 512) plane += 8;  // off multiples of 4 KiB
  // The target is all zeros between calls: the unpack below clears what it reads, and the
  // scatter writes only inside the slab it unpacks.
  if (scatter3_.size() != 3 * plane * std::size_t(nz)) scatter3_.assign(3 * plane * nz, 0.0);
  double* s3 = scatter3_.data();
  const std::size_t row0 = n0 * std::size_t(jlo), rows = n0 * std::size_t(jhi - jlo + 1);
  p2m_scatter(grid_, periodic_, kernel_, p, sorted ? nullptr : order_.data(), block_start_.data(),
              nblocks, phased, inv_h3, Scatter3{s3, n0, plane});
  // Unpack (omega = or += the scattered sums, node by node: the same sums in the same order),
  // clearing the target behind.
  if (!accumulate && !whole)
    for (int c = 0; c < 3; ++c) std::fill(omega.c[c].begin(), omega.c[c].end(), 0.0);
#pragma omp parallel for schedule(static)
  for (int k = klo; k <= khi; ++k) {
    double* src = s3 + 3 * (plane * std::size_t(k) + row0);
    const std::size_t off = n01 * std::size_t(k) + row0;
    double* w0 = omega.c[0].data() + off;
    double* w1 = omega.c[1].data() + off;
    double* w2 = omega.c[2].data() + off;
    if (accumulate) {
      for (std::size_t i = 0; i < rows; ++i) {
        w0[i] += src[3 * i];
        w1[i] += src[3 * i + 1];
        w2[i] += src[3 * i + 2];
      }
    } else {
      for (std::size_t i = 0; i < rows; ++i) {
        w0[i] = src[3 * i];
        w1[i] = src[3 * i + 1];
        w2[i] = src[3 * i + 2];
      }
    }
    std::fill_n(src, 3 * rows, 0.0);
  }
  s3[0] = s3[1] = s3[2] = 0.0;  // (edge stencils send their zero weights to node 0)
}

void Interpolator::m2p(const std::vector<const double*>& fields,
                       const std::array<const double*, 3>& x, std::size_t npoints,
                       const std::vector<double*>& out) const {
  FLAPSIM_CHECK(fields.size() == out.size(), "m2p: one output per field");
  const int nf = static_cast<int>(fields.size());
  FLAPSIM_CHECK(nf <= 16, "m2p: at most 16 fields at once");
  m2p_run(grid_, periodic_, kernel_, fields.data(), nf, x, npoints, out.data());
}

void Interpolator::m2p_interleaved(const double* f, int nf, const std::array<const double*, 3>& x,
                                   std::size_t npoints, const std::vector<double*>& out) const {
  FLAPSIM_CHECK(nf >= 1 && nf <= 16 && int(out.size()) == nf, "m2p: 1..16 fields, one output each");
  m2p_interleaved_run(grid_, periodic_, kernel_, f, nf, x, npoints, out.data());
}

}  // namespace flapsim::vpm
