// The per-point stencils of the particle <-> mesh interpolation (interp.hpp) and the loops that
// apply them: interior stencils (separable weights, whole stencil inside the grid, vectorised
// x-runs) for P2M scatters and M2P gathers, and the edge stencils (wrapped or clipped, weight 0
// outside an unbounded grid). Private to interp.cpp, which compiles them into its AVX2 and
// baseline clones (hence the internal linkage).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "flapsim/vpm/grid.hpp"
#include "flapsim/vpm/kernels.hpp"

namespace flapsim::vpm {
namespace {

// Node indices of a 1-D stencil along one axis; valid[b] false for nodes outside an unbounded
// grid.
struct Axis {
  int idx[6];
  bool valid[6];
};

inline Axis axis_nodes(int i0, int m, int n, bool periodic) {
  Axis ax;
  for (int b = 0; b < m; ++b) {
    int i = i0 + b;
    if (periodic) {
      i %= n;
      if (i < 0) i += n;
      ax.idx[b] = i;
      ax.valid[b] = true;
    } else {
      ax.idx[b] = i;
      ax.valid[b] = (i >= 0 && i < n);
    }
  }
  return ax;
}

// One point's stencil near an edge, per axis: the M weights (kernels.hpp, stencil1) and node
// indices, wrapped along periodic axes; weight 0 and index 0 for nodes outside an unbounded grid.
struct EdgeStencil {
  Stencil1 st[3];
  Axis ax[3];
  EdgeStencil(Kernel kernel, const Grid& g, const std::array<bool, 3>& periodic, int m, double x,
              double y, double z) {
    const double xs[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) {
      st[a] = stencil1(kernel, (xs[a] - g.origin[a]) / g.h);
      ax[a] = axis_nodes(st[a].i0, m, g.n[a], periodic[a]);
      for (int b = 0; b < m; ++b)
        if (!ax[a].valid[b]) {
          st[a].w[b] = 0.0;
          ax[a].idx[b] = 0;
        }
    }
  }
};

// Tensor-product weights w = wx (wy wz) and node indices of one point's stencil (M^3 entries,
// z slowest, x fastest; EdgeStencil's zeros outside an unbounded grid). Index i + n0 j +
// zstride k (zstride 0: the grid's n0 n1).
template <int M>
inline void point_stencil(Kernel kernel, const Grid& g, const std::array<bool, 3>& periodic,
                          double x, double y, double z, double* w, std::size_t* id,
                          std::size_t zstride = 0) {
  const EdgeStencil es(kernel, g, periodic, M, x, y, z);
  const Stencil1* st = es.st;
  const Axis* ax = es.ax;
  const std::size_t n0 = std::size_t(g.n[0]);
  const std::size_t n01 = zstride > 0 ? zstride : n0 * std::size_t(g.n[1]);
  int q = 0;
  for (int kk = 0; kk < M; ++kk) {
    const double wz = st[2].w[kk];
    const std::size_t oz = n01 * std::size_t(ax[2].idx[kk]);
    for (int jj = 0; jj < M; ++jj) {
      const double wyz = st[1].w[jj] * wz;
      const std::size_t oyz = oz + n0 * std::size_t(ax[1].idx[jj]);
      for (int ii = 0; ii < M; ++ii, ++q) {
        w[q] = st[0].w[ii] * wyz;
        id[q] = oyz + std::size_t(ax[0].idx[ii]);
      }
    }
  }
}

// 1-D stencil of a point at grid coordinate s for the M-node kernel: first node i0 and the M
// weights. Returns false when the stencil leaves the nodes [0, n) (callers then take the general
// path, which wraps or clips). M4' is evaluated as its four cubic pieces in t = s - floor(s),
// branch-free: W(1+t), W(t), W(1-t), W(2-t) (kernels.hpp; equal to m4p() to round-off).
template <int M>
inline bool axis_stencil(Kernel kernel, double s, int n, int& i0, double* w) {
  const double fl = std::floor(s);
  if (!(fl - (M / 2 - 1) >= 0.0 && fl + M / 2 <= n - 1)) return false;  // also rejects NaN
  i0 = static_cast<int>(fl) - (M / 2 - 1);
  if constexpr (M == 4) {
    const double t = s - fl, u = 1.0 - t;
    w[0] = -0.5 * t * u * u;
    w[1] = 1.0 + t * t * (1.5 * t - 2.5);
    w[2] = 1.0 + u * u * (1.5 * u - 2.5);
    w[3] = -0.5 * t * t * u;
  } else {
    const Stencil1 st = stencil1(kernel, s);
    for (int a = 0; a < M; ++a) w[a] = st.w[a];
  }
  return true;
}

// Offsets (in nodes) of the M x M x-rows of a stencil from its first node, row r = jj + M kk.
template <int M>
struct RowOffsets {
  std::size_t off[M * M];
  explicit RowOffsets(const Grid& g) {
    const std::size_t n0 = std::size_t(g.n[0]), n01 = n0 * std::size_t(g.n[1]);
    for (int kk = 0; kk < M; ++kk)
      for (int jj = 0; jj < M; ++jj) off[jj + M * kk] = n01 * kk + n0 * jj;
  }
};

// Interior stencil of a point (whole stencil inside the grid, no wrap): first node index and
// the 1-D weights per axis. Returns false otherwise.
template <int M>
struct PointStencil {
  std::size_t base;
  int i0, j0, k0;
  double wx[M], wyz[M * M];
  bool set(Kernel kernel, const Grid& g, const double* s) {
    double wy[M], wz[M];
    if (!axis_stencil<M>(kernel, s[0], g.n[0], i0, wx) ||
        !axis_stencil<M>(kernel, s[1], g.n[1], j0, wy) ||
        !axis_stencil<M>(kernel, s[2], g.n[2], k0, wz))
      return false;
    for (int kk = 0; kk < M; ++kk)
      for (int jj = 0; jj < M; ++jj) wyz[jj + M * kk] = wy[jj] * wz[kk];
    base = g.index(i0, j0, k0);
    return true;
  }
};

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
