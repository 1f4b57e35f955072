// The loops of the particle <-> mesh interpolation (interp.hpp) over one point's stencil
// (interp_stencil.hpp): M2P gathers and P2M scatters, interior (vectorised x-runs) and near an
// edge (row by row). Private to interp.cpp, which compiles them into its AVX2 and baseline
// clones (hence the internal linkage).
#pragma once

#include <cstddef>
#include <cstring>

#include "flapsim/vpm/grid.hpp"
#include "flapsim/vpm/interp_stencil.hpp"

namespace flapsim::vpm {
namespace {

// acc[f] = sum over the stencil of W f (NF > 0: compile-time field count; NF = 0: nf fields).
template <int M, int NF>
inline void gather_interior(const PointStencil<M>& ps, const RowOffsets<M>& rows,
                            const double* const* fields, int nf, double* acc) {
  const int nfr = NF > 0 ? NF : nf;
  for (int f = 0; f < nfr; ++f) {
    const double* fv = fields[f] + ps.base;
    double a = 0.0;
    for (int r = 0; r < M * M; ++r) {
      const double* row = fv + rows.off[r];
      double c = 0.0;
      for (int ii = 0; ii < M; ++ii) c += ps.wx[ii] * row[ii];
      a += ps.wyz[r] * c;
    }
    acc[f] = a;
  }
}

// Interleaved fields: acc[c] = sum over the stencil of W f[nf node + c].
template <int M, int NF>
inline void gather_interleaved(const PointStencil<M>& ps, const RowOffsets<M>& rows,
                               const double* f, int nf, double* acc) {
  const int nfr = NF > 0 ? NF : nf;
  double a[16];
  for (int c = 0; c < nfr; ++c) a[c] = 0.0;
  for (int r = 0; r < M * M; ++r) {
    const double* row = f + std::size_t(nfr) * (ps.base + rows.off[r]);
    double t[16];
    for (int c = 0; c < nfr; ++c) t[c] = 0.0;
    for (int ii = 0; ii < M; ++ii)
      for (int c = 0; c < nfr; ++c) t[c] += ps.wx[ii] * row[nfr * ii + c];
    for (int c = 0; c < nfr; ++c) a[c] += ps.wyz[r] * t[c];
  }
  for (int c = 0; c < nfr; ++c) acc[c] = a[c];
}

// Four doubles as one vector value (GCC/Clang vector extension): element-wise IEEE operations
// that each clone compiles to its widest registers (one AVX2 ymm, or two SSE2 xmm), so the
// results do not depend on the clone. Loads and stores are unaligned.
using V4 = double __attribute__((vector_size(32)));
// (by reference: a vector argument or return value would depend on the clone's ABI)
inline void load4(V4& v, const double* p) { std::memcpy(&v, p, sizeof v); }
inline void store4(double* p, const V4& v) { std::memcpy(p, &v, sizeof v); }

// M4' and six interleaved fields (the stage M2P), written out so that the compiler packs the
// six components of a node into vector registers (the generic loop vectorised across nodes
// with shuffles): the same operations in the same order as the generic version.
template <>
inline void gather_interleaved<4, 6>(const PointStencil<4>& ps, const RowOffsets<4>& rows,
                                     const double* f, int, double* acc) {
  double a0 = 0, a1 = 0, a2 = 0, a3 = 0, a4 = 0, a5 = 0;
  for (int r = 0; r < 16; ++r) {
    const double* row = f + 6 * (ps.base + rows.off[r]);
    double t0 = 0, t1 = 0, t2 = 0, t3 = 0, t4 = 0, t5 = 0;
#pragma GCC unroll 4
    for (int ii = 0; ii < 4; ++ii) {
      const double w = ps.wx[ii];
      const double* v = row + 6 * ii;
      t0 += w * v[0];
      t1 += w * v[1];
      t2 += w * v[2];
      t3 += w * v[3];
      t4 += w * v[4];
      t5 += w * v[5];
    }
    const double wr = ps.wyz[r];
    a0 += wr * t0;
    a1 += wr * t1;
    a2 += wr * t2;
    a3 += wr * t3;
    a4 += wr * t4;
    a5 += wr * t5;
  }
  acc[0] = a0;
  acc[1] = a1;
  acc[2] = a2;
  acc[3] = a3;
  acc[4] = a4;
  acc[5] = a5;
}

// P2M target: the three components interleaved per node, z-planes `plane` nodes apart (n0 n1
// plus padding). Interleaving keeps a stencil row of the three components in two cache lines,
// and the padding keeps the stencil's z-rows out of the same cache sets: with the grid's own
// layout the 4 z-rows x 3 component arrays of a row sit at addresses equal modulo 4 KiB
// (n0 n1 8 B is a multiple of 4 KiB), twelve lines competing for the eight ways of an L1 set.
struct Scatter3 {
  double* s3;  // 3 * plane * n2 values
  std::size_t n0, plane;
  std::size_t node(int i, int j, int k) const {
    return std::size_t(i) + n0 * std::size_t(j) + plane * std::size_t(k);
  }
};

template <int M>
inline void scatter_interior(const PointStencil<M>& ps, const Scatter3& t, const double* a) {
  const std::size_t base = 3 * t.node(ps.i0, ps.j0, ps.k0);
  for (int kk = 0; kk < M; ++kk)
    for (int jj = 0; jj < M; ++jj) {
      const double wyz = ps.wyz[jj + M * kk];
      const double b0 = a[0] * wyz, b1 = a[1] * wyz, b2 = a[2] * wyz;
      double* __restrict row = t.s3 + base + 3 * (t.plane * kk + t.n0 * jj);
      for (int ii = 0; ii < M; ++ii) {
        row[3 * ii] += ps.wx[ii] * b0;
        row[3 * ii + 1] += ps.wx[ii] * b1;
        row[3 * ii + 2] += ps.wx[ii] * b2;
      }
    }
}

// M4': the stencil's x-run of 4 nodes x 3 components is 12 contiguous values (three
// vectors), updated as run[e] += W[e] (A[e] wyz) with W = (wx0, wx0, wx0, wx1, ...) and
// A = (a0, a1, a2, a0, ...): the same products as the generic loop, wx (a wyz).
template <>
inline void scatter_interior<4>(const PointStencil<4>& ps, const Scatter3& t, const double* a) {
  const double* x = ps.wx;
  const V4 A0{a[0], a[1], a[2], a[0]}, A1{a[1], a[2], a[0], a[1]}, A2{a[2], a[0], a[1], a[2]};
  const V4 W0{x[0], x[0], x[0], x[1]}, W1{x[1], x[1], x[2], x[2]}, W2{x[2], x[3], x[3], x[3]};
  double* const base = t.s3 + 3 * t.node(ps.i0, ps.j0, ps.k0);
  for (int kk = 0; kk < 4; ++kk)
    for (int jj = 0; jj < 4; ++jj) {
      const double w = ps.wyz[jj + 4 * kk];
      double* run = base + 3 * (t.plane * kk + t.n0 * jj);
      V4 r0, r1, r2;
      load4(r0, run), load4(r1, run + 4), load4(r2, run + 8);
      r0 += W0 * (A0 * w), r1 += W1 * (A1 * w), r2 += W2 * (A2 * w);
      store4(run, r0), store4(run + 4, r1), store4(run + 8, r2);
    }
}

// Near an edge (wrapped or clipped), row by row: the products and the order of point_stencil
// and its loop over the M^3 nodes, without the tables. P2M of strengths a (1/s) into t.
template <int M>
inline void scatter_edge(const EdgeStencil& es, const Scatter3& t, const double* a) {
  for (int kk = 0; kk < M; ++kk) {
    const double wz = es.st[2].w[kk];
    const std::size_t oz = t.plane * std::size_t(es.ax[2].idx[kk]);
    for (int jj = 0; jj < M; ++jj) {
      const double wyz = es.st[1].w[jj] * wz;
      double* row = t.s3 + 3 * (oz + t.n0 * std::size_t(es.ax[1].idx[jj]));
      for (int ii = 0; ii < M; ++ii) {
        const double w = es.st[0].w[ii] * wyz;
        double* v = row + 3 * std::size_t(es.ax[0].idx[ii]);
        v[0] += w * a[0];
        v[1] += w * a[1];
        v[2] += w * a[2];
      }
    }
  }
}

// M2P of six interleaved fields f[6 node + c] near an edge, the same way: acc[c] (6 values).
template <int M>
inline void gather_edge6(const EdgeStencil& es, const Grid& g, const double* f, double* acc) {
  const std::size_t n0 = std::size_t(g.n[0]), n01 = n0 * std::size_t(g.n[1]);
  double a0 = 0, a1 = 0, a2 = 0, a3 = 0, a4 = 0, a5 = 0;
  for (int kk = 0; kk < M; ++kk) {
    const double wz = es.st[2].w[kk];
    const std::size_t oz = n01 * std::size_t(es.ax[2].idx[kk]);
    for (int jj = 0; jj < M; ++jj) {
      const double wyz = es.st[1].w[jj] * wz;
      const double* row = f + 6 * (oz + n0 * std::size_t(es.ax[1].idx[jj]));
      for (int ii = 0; ii < M; ++ii) {
        const double w = es.st[0].w[ii] * wyz;
        const double* v = row + 6 * std::size_t(es.ax[0].idx[ii]);
        a0 += w * v[0], a1 += w * v[1], a2 += w * v[2];
        a3 += w * v[3], a4 += w * v[4], a5 += w * v[5];
      }
    }
  }
  acc[0] = a0, acc[1] = a1, acc[2] = a2, acc[3] = a3, acc[4] = a4, acc[5] = a5;
}

}  // namespace
}  // namespace flapsim::vpm
