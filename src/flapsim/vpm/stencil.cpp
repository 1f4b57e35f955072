#include "flapsim/vpm/stencil.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::vpm {

Stencils::Stencils(const Grid& grid, std::array<bool, 3> periodic)
    : grid_(grid), periodic_(periodic) {
  const double h = grid_.h;
  stride_ = {1, std::size_t(grid_.n[0]), std::size_t(grid_.n[0]) * std::size_t(grid_.n[1])};
  const std::array<double, 5> c1{1.0 / (12 * h), -8.0 / (12 * h), 0.0, 8.0 / (12 * h),
                                 -1.0 / (12 * h)};
  const std::array<double, 5> c2{-1.0 / (12 * h * h), 16.0 / (12 * h * h), -30.0 / (12 * h * h),
                                 16.0 / (12 * h * h), -1.0 / (12 * h * h)};
  const std::array<double, 5> c4{1.0, -4.0, 6.0, -4.0, 1.0};
  for (int a = 0; a < 3; ++a) {
    const int n = grid_.n[a];
    FLAPSIM_CHECK(n >= 1, "grid axis without nodes");
    if (!periodic_[a]) FLAPSIM_CHECK(n >= 5, "an unbounded axis needs at least 5 nodes");
    Axis& A = ax_[a];
    A.off.resize(n);
    A.d1.resize(n);
    A.d2.resize(n);
    A.f4.resize(n);
    for (int i = 0; i < n; ++i) {
      for (int t = 0; t < 5; ++t) {
        int j = i + t - 2;
        if (periodic_[a]) {
          j %= n;
          if (j < 0) j += n;
          A.off[i][t] = j - i;
          A.d1[i][t] = c1[t];
          A.d2[i][t] = c2[t];
          A.f4[i][t] = c4[t];
        } else {
          const bool in = (j >= 0 && j < n);
          A.off[i][t] = in ? j - i : 0;
          A.d1[i][t] = c1[t];
          A.d2[i][t] = in ? c2[t] : 0.0;
          A.f4[i][t] = in ? c4[t] : 0.0;
        }
      }
      if (!periodic_[a]) {
        // D1 closures: second order, one-sided at the end nodes.
        const double r = 1.0 / (2 * h);
        if (i == 0) A.d1[i] = {0, 0, -3 * r, 4 * r, -1 * r};
        if (i == 1 || i == n - 2) A.d1[i] = {0, -r, 0, r, 0};
        if (i == n - 1) A.d1[i] = {r, -4 * r, 3 * r, 0, 0};
        if (i == 0) A.off[i] = {0, 0, 0, 1, 2};
        if (i == 1) A.off[i] = {0, -1, 0, 1, 2};
        if (i == n - 2) A.off[i] = {-2, -1, 0, 1, 0};
        if (i == n - 1) A.off[i] = {-2, -1, 0, 0, 0};
      }
    }
  }
}

namespace {

inline double apply(const double* f, std::size_t id, std::size_t stride,
                    const std::array<int, 5>& off, const std::array<double, 5>& w) {
  double s = 0.0;
  for (int t = 0; t < 5; ++t) {
    s += w[t] * f[static_cast<std::ptrdiff_t>(id) +
                  static_cast<std::ptrdiff_t>(off[t]) * static_cast<std::ptrdiff_t>(stride)];
  }
  return s;
}

}  // namespace

Mat3 Stencils::gradient_at(const VectorField& u, int i, int j, int k) const {
  const std::size_t id = grid_.index(i, j, k);
  const int ii[3] = {i, j, k};
  Mat3 G;
  for (int c = 0; c < 3; ++c) {
    const Axis& A = ax_[c];
    for (int r = 0; r < 3; ++r)
      G(r, c) = apply(u.c[r].data(), id, stride_[c], A.off[ii[c]], A.d1[ii[c]]);
  }
  return G;
}

namespace {

// The x-interior of one x-row (len nodes from node index `row`, 2 <= i <= n0 - 3: plain centred
// stencils along x; along y and z the row's own stencils, offsets off[a] and weights c1[a], c2[a],
// the same for every node of the row, closures and wrap included): out[0..len) = |grad u|^2,
// out[len (1 + r) + i] = rhs_r, with the same weights and the same order of operations as the
// general path. Written as loops over the row so that they vectorise; compiled for AVX2 and
// baseline x86-64 (same IEEE operations, same bits).
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
void interior_row(int len, std::size_t row, const VectorField& u, const VectorField& omega,
                  double nu, const std::array<std::array<double, 5>, 3>& c1,
                  const std::array<std::array<double, 5>, 3>& c2,
                  const std::array<std::array<int, 5>, 3>& off,
                  const std::array<std::ptrdiff_t, 3>& sd, double* __restrict out) {
  const double* u0 = u.c[0].data() + row;
  const double* u1 = u.c[1].data() + row;
  const double* u2 = u.c[2].data() + row;
  const double* w0p = omega.c[0].data() + row;
  const double* w1p = omega.c[1].data() + row;
  const double* w2p = omega.c[2].data() + row;
  double* __restrict g2o = out;
  double* __restrict so0 = out + len;
  double* __restrict so1 = out + 2 * len;
  double* __restrict so2 = out + 3 * len;
  const std::ptrdiff_t st[3] = {sd[0], sd[1], sd[2]};
  // Local copies (registers): loads through the references could alias the outputs.
  double k1[3][5], k2[3][5];
  std::ptrdiff_t o[3][5];  // offsets in values
  for (int c = 0; c < 3; ++c)
    for (int t = 0; t < 5; ++t) {
      k1[c][t] = c1[c][t];
      k2[c][t] = c2[c][t];
      o[c][t] = std::ptrdiff_t(off[c][t]) * st[c];
    }
#define FLAPSIM_D(K, F, C, I)                                            \
  (((((0.0 + K[C][0] * F[(I) + o[C][0]]) + K[C][1] * F[(I) + o[C][1]]) + \
     K[C][2] * F[(I) + o[C][2]]) +                                       \
    K[C][3] * F[(I) + o[C][3]]) +                                        \
   K[C][4] * F[(I) + o[C][4]])
  const bool visc = nu != 0.0;
  for (int i = 0; i < len; ++i) {
    const double g00 = FLAPSIM_D(k1, u0, 0, i), g01 = FLAPSIM_D(k1, u0, 1, i),
                 g02 = FLAPSIM_D(k1, u0, 2, i);
    const double g10 = FLAPSIM_D(k1, u1, 0, i), g11 = FLAPSIM_D(k1, u1, 1, i),
                 g12 = FLAPSIM_D(k1, u1, 2, i);
    const double g20 = FLAPSIM_D(k1, u2, 0, i), g21 = FLAPSIM_D(k1, u2, 1, i),
                 g22 = FLAPSIM_D(k1, u2, 2, i);
    double g2 = 0.0;
    g2 += g00 * g00;
    g2 += g01 * g01;
    g2 += g02 * g02;
    g2 += g10 * g10;
    g2 += g11 * g11;
    g2 += g12 * g12;
    g2 += g20 * g20;
    g2 += g21 * g21;
    g2 += g22 * g22;
    g2o[i] = g2;
    const double w0 = w0p[i], w1 = w1p[i], w2 = w2p[i];
    const double s0 = g00 * w0 + g01 * w1 + g02 * w2;
    const double s1 = g10 * w0 + g11 * w1 + g12 * w2;
    const double s2 = g20 * w0 + g21 * w1 + g22 * w2;
    so0[i] = s0;
    so1[i] = s1;
    so2[i] = s2;
  }
  if (visc)  // a second pass (branch-free loops vectorise), the same sum s + nu lap omega
    for (int i = 0; i < len; ++i) {
      so0[i] += nu * (((0.0 + FLAPSIM_D(k2, w0p, 0, i)) + FLAPSIM_D(k2, w0p, 1, i)) +
                      FLAPSIM_D(k2, w0p, 2, i));
      so1[i] += nu * (((0.0 + FLAPSIM_D(k2, w1p, 0, i)) + FLAPSIM_D(k2, w1p, 1, i)) +
                      FLAPSIM_D(k2, w1p, 2, i));
      so2[i] += nu * (((0.0 + FLAPSIM_D(k2, w2p, 0, i)) + FLAPSIM_D(k2, w2p, 1, i)) +
                      FLAPSIM_D(k2, w2p, 2, i));
    }
#undef FLAPSIM_D
}

// One D1 difference along a row: out[i] = sum_t k[t] f[i + o[t]] (o: offsets in values) for
// i < len, summed from 0 in the order t = 0..4 of the general path's apply().
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
void row_difference(int len, const double* f, const std::ptrdiff_t* o, const double* k,
                    double* __restrict out) {
  const double k0 = k[0], k1 = k[1], k2 = k[2], k3 = k[3], k4 = k[4];
  const std::ptrdiff_t o0 = o[0], o1 = o[1], o2 = o[2], o3 = o[3], o4 = o[4];
  for (int i = 0; i < len; ++i)
    out[i] = ((((0.0 + k0 * f[i + o0]) + k1 * f[i + o1]) + k2 * f[i + o2]) + k3 * f[i + o3]) +
             k4 * f[i + o4];
}

}  // namespace

double Stencils::stretching_diffusion(const VectorField& u, const VectorField& omega, double nu,
                                      VectorField& rhs) const {
  for (auto& c : rhs.c) c.resize(grid_.size());
  return stretching_sweep(u, omega, nu, &rhs, nullptr);
}

double Stencils::stretching_diffusion_interleaved(const VectorField& u, const VectorField& omega,
                                                  double nu, std::vector<double>& f6) const {
  f6.resize(6 * grid_.size());
  return stretching_sweep(u, omega, nu, nullptr, f6.data());
}

// One sweep over the nodes; the general path uses the per-node stencil tables (closures,
// wrap), the row path (2 <= i <= n0 - 3 along x, plain centred there; along y and z the row's
// own table entries, fixed along the row) the same weights and offsets, summed in the same
// order, so both give identical values.
double Stencils::stretching_sweep(const VectorField& u, const VectorField& omega, double nu,
                                  VectorField* rhs, double* f6) const {
  const int n0 = grid_.n[0], n1 = grid_.n[1], n2 = grid_.n[2];
  const bool fast = n0 >= 5;  // (the x-interior 2 <= i <= n0 - 3 exists)
  std::array<std::ptrdiff_t, 3> sd{};
  for (int a = 0; a < 3; ++a) sd[a] = static_cast<std::ptrdiff_t>(stride_[a]);
  std::vector<double> slab_max(n2, 0.0);
#pragma omp parallel
  {
    std::vector<double> tmp(4 * std::size_t(std::max(n0, 4)));  // g2 and rhs of one interior row
#pragma omp for schedule(static)
    for (int k = 0; k < n2; ++k) {
      double mx = 0.0;
      auto store = [&](std::size_t id, const double* s, const double* uu) {
        if (rhs) {
          for (int r = 0; r < 3; ++r) rhs->c[r][id] = s[r];
        } else {
          double* o = f6 + 6 * id;
          for (int r = 0; r < 3; ++r) {
            o[r] = uu[r];
            o[3 + r] = s[r];
          }
        }
      };
      auto general = [&](int i, int j) {
        const std::size_t id = grid_.index(i, j, k);
        const int ii[3] = {i, j, k};
        double G[3][3];
        for (int c = 0; c < 3; ++c) {
          const Axis& A = ax_[c];
          for (int r = 0; r < 3; ++r)
            G[r][c] = apply(u.c[r].data(), id, stride_[c], A.off[ii[c]], A.d1[ii[c]]);
        }
        double g2 = 0.0;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) g2 += G[r][c] * G[r][c];
        if (!(g2 <= mx)) mx = g2;  // lets a NaN through
        const double w0 = omega.c[0][id], w1 = omega.c[1][id], w2 = omega.c[2][id];
        double sv[3], uu[3];
        for (int r = 0; r < 3; ++r) {
          double s = G[r][0] * w0 + G[r][1] * w1 + G[r][2] * w2;  // (omega . grad) u_r
          if (nu != 0.0) {
            double lap = 0.0;
            for (int c = 0; c < 3; ++c)
              lap += apply(omega.c[r].data(), id, stride_[c], ax_[c].off[ii[c]], ax_[c].d2[ii[c]]);
            s += nu * lap;
          }
          sv[r] = s;
          uu[r] = u.c[r][id];
        }
        store(id, sv, uu);
      };
      for (int j = 0; j < n1; ++j) {
        if (!fast) {
          for (int i = 0; i < n0; ++i) general(i, j);
          continue;
        }
        for (int i = 0; i < 2; ++i) general(i, j);
        const std::size_t row = grid_.index(0, j, k) + 2;
        const int len = n0 - 4;
        // The row's stencils: x at node 2 (plain centred), y at j, z at k.
        const std::array<std::array<double, 5>, 3> c1{ax_[0].d1[2], ax_[1].d1[j], ax_[2].d1[k]},
            c2{ax_[0].d2[2], ax_[1].d2[j], ax_[2].d2[k]};
        const std::array<std::array<int, 5>, 3> off{ax_[0].off[2], ax_[1].off[j], ax_[2].off[k]};
        interior_row(len, row, u, omega, nu, c1, c2, off, sd, tmp.data());
        const double* g2 = tmp.data();
        for (int i = 0; i < len; ++i)
          if (!(g2[i] <= mx)) mx = g2[i];  // same order as the general path: lets a NaN through
        const double* sr[3] = {tmp.data() + len, tmp.data() + 2 * len, tmp.data() + 3 * len};
        for (int i = 0; i < len; ++i) {
          const std::size_t id = row + std::size_t(i);
          const double sv[3] = {sr[0][i], sr[1][i], sr[2][i]};
          const double uu[3] = {u.c[0][id], u.c[1][id], u.c[2][id]};
          store(id, sv, uu);
        }
        for (int i = std::max(2, n0 - 2); i < n0; ++i) general(i, j);
      }
      slab_max[k] = mx;
    }
  }
  double mx = 0.0;
  for (double v : slab_max)
    if (!(v <= mx)) mx = v;
  return std::sqrt(mx);
}

// D1 tables of the x-row (j, k) for its x-interior 2 <= i <= n0 - 3: per axis the offsets (in
// values) and weights of node (2, j, k), i.e. plain centred along x, the row's own along y, z.
void Stencils::row_tables(int j, int k, std::ptrdiff_t (&o)[3][5], double (&w)[3][5]) const {
  const int ii[3] = {2, j, k};
  for (int c = 0; c < 3; ++c)
    for (int t = 0; t < 5; ++t) {
      o[c][t] = std::ptrdiff_t(ax_[c].off[ii[c]][t]) * std::ptrdiff_t(stride_[c]);
      w[c][t] = ax_[c].d1[ii[c]][t];
    }
}

// Per node as gradient_at; along the x-interior of each row by row_difference (the same sums).
void Stencils::curl(const VectorField& u, VectorField& w) const {
  const std::size_t N = grid_.size();
  for (auto& c : w.c) c.resize(N);
  const int n0 = grid_.n[0], n1 = grid_.n[1], n2 = grid_.n[2];
  const int len = n0 >= 5 ? n0 - 4 : 0;
#pragma omp parallel
  {
    std::vector<double> da(std::size_t(len) + 1), db(std::size_t(len) + 1);
#pragma omp for schedule(static)
    for (int k = 0; k < n2; ++k) {
      for (int j = 0; j < n1; ++j) {
        auto node = [&](int i) {
          const Mat3 G = gradient_at(u, i, j, k);
          const std::size_t id = grid_.index(i, j, k);
          w.c[0][id] = G(2, 1) - G(1, 2);
          w.c[1][id] = G(0, 2) - G(2, 0);
          w.c[2][id] = G(1, 0) - G(0, 1);
        };
        if (len == 0) {
          for (int i = 0; i < n0; ++i) node(i);
          continue;
        }
        for (int i = 0; i < 2; ++i) node(i);
        std::ptrdiff_t o[3][5];
        double kw[3][5];
        row_tables(j, k, o, kw);
        const std::size_t b = grid_.index(2, j, k);
        // w_r = d u_p / d x_q - d u_q' / d x_p' for (p, q), (q', p') = (2, 1), (1, 2); (0, 2),
        // (2, 0); (1, 0), (0, 1).
        const int terms[3][4] = {{2, 1, 1, 2}, {0, 2, 2, 0}, {1, 0, 0, 1}};
        for (int r = 0; r < 3; ++r) {
          const int* q = terms[r];
          row_difference(len, u.c[q[0]].data() + b, o[q[1]], kw[q[1]], da.data());
          row_difference(len, u.c[q[2]].data() + b, o[q[3]], kw[q[3]], db.data());
          double* out = w.c[r].data() + b;
          for (int i = 0; i < len; ++i) out[i] = da[i] - db[i];
        }
        for (int i = n0 - 2; i < n0; ++i) node(i);
      }
    }
  }
}

void Stencils::divergence(const VectorField& w, ScalarField& d) const {
  d.v.resize(grid_.size());
  const int n0 = grid_.n[0], n1 = grid_.n[1], n2 = grid_.n[2];
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k) {
    for (int j = 0; j < n1; ++j) {
      for (int i = 0; i < n0; ++i) {
        const std::size_t id = grid_.index(i, j, k);
        const int ii[3] = {i, j, k};
        double s = 0.0;
        for (int c = 0; c < 3; ++c)
          s += apply(w.c[c].data(), id, stride_[c], ax_[c].off[ii[c]], ax_[c].d1[ii[c]]);
        d.v[id] = s;
      }
    }
  }
}

double Stencils::max_divergence(const VectorField& w) const {
  const int n0 = grid_.n[0], n1 = grid_.n[1], n2 = grid_.n[2];
  const int len = n0 >= 5 ? n0 - 4 : 0;
  std::vector<double> slab_max(n2, 0.0);
#pragma omp parallel
  {
    std::vector<double> d(std::size_t(len) + 1), s(std::size_t(len) + 1);
#pragma omp for schedule(static)
    for (int k = 0; k < n2; ++k) {
      double mx = 0.0;
      for (int j = 0; j < n1; ++j) {
        auto node = [&](int i) {
          const std::size_t id = grid_.index(i, j, k);
          const int ii[3] = {i, j, k};
          double sum = 0.0;
          for (int c = 0; c < 3; ++c)
            sum += apply(w.c[c].data(), id, stride_[c], ax_[c].off[ii[c]], ax_[c].d1[ii[c]]);
          mx = std::max(mx, std::fabs(sum));
        };
        if (len == 0) {
          for (int i = 0; i < n0; ++i) node(i);
          continue;
        }
        for (int i = 0; i < 2; ++i) node(i);
        std::ptrdiff_t o[3][5];
        double kw[3][5];
        row_tables(j, k, o, kw);
        const std::size_t b = grid_.index(2, j, k);
        std::fill(s.begin(), s.end(), 0.0);  // sum = ((0 + D0 w0) + D1 w1) + D2 w2
        for (int c = 0; c < 3; ++c) {
          row_difference(len, w.c[c].data() + b, o[c], kw[c], d.data());
          for (int i = 0; i < len; ++i) s[i] += d[i];
        }
        for (int i = 0; i < len; ++i) mx = std::max(mx, std::fabs(s[i]));
        for (int i = n0 - 2; i < n0; ++i) node(i);
      }
      slab_max[k] = mx;
    }
  }
  double mx = 0.0;
  for (double v : slab_max) mx = std::max(mx, v);
  return mx;
}

void Stencils::q_criterion(const VectorField& u, ScalarField& q) const {
  q.v.resize(grid_.size());
  const int n0 = grid_.n[0], n1 = grid_.n[1], n2 = grid_.n[2];
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n2; ++k) {
    for (int j = 0; j < n1; ++j) {
      for (int i = 0; i < n0; ++i) {
        const Mat3 G = gradient_at(u, i, j, k);
        const Mat3 S = 0.5 * (G + G.transpose());
        const Mat3 W = 0.5 * (G - G.transpose());
        q.v[grid_.index(i, j, k)] = 0.5 * (W.squaredNorm() - S.squaredNorm());
      }
    }
  }
}

void Stencils::filter4(VectorField& f, double sigma, std::vector<double>& scratch) const {
  FLAPSIM_CHECK(sigma >= 0.0 && sigma <= 1.0, "filter strength sigma must lie in [0, 1]");
  const std::size_t N = grid_.size();
  scratch.resize(N);
  const int n0 = grid_.n[0], n1 = grid_.n[1], n2 = grid_.n[2];
  const double s16 = sigma / 16.0;
  for (int comp = 0; comp < 3; ++comp) {
    std::vector<double>& v = f.c[comp];
    for (int a = 0; a < 3; ++a) {
      const Axis& A = ax_[a];
#pragma omp parallel for schedule(static)
      for (int k = 0; k < n2; ++k) {
        for (int j = 0; j < n1; ++j) {
          for (int i = 0; i < n0; ++i) {
            const std::size_t id = grid_.index(i, j, k);
            const int ii[3] = {i, j, k};
            scratch[id] = v[id] - s16 * apply(v.data(), id, stride_[a], A.off[ii[a]], A.f4[ii[a]]);
          }
        }
      }
      v.swap(scratch);
    }
  }
}

}  // namespace flapsim::vpm
