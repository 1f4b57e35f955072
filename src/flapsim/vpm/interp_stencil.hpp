// The per-point stencils of the particle <-> mesh interpolation (interp.hpp): interior stencils
// (separable weights, whole stencil inside the grid) and edge stencils (wrapped or clipped,
// weight 0 outside an unbounded grid); interp_loops.hpp applies them. Private to interp.cpp,
// which compiles them into its AVX2 and baseline clones (hence the internal linkage).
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

}  // namespace
}  // namespace flapsim::vpm
