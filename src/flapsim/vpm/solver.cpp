#include "flapsim/vpm/solver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/interp.hpp"
#include "flapsim/vpm/poisson.hpp"
#include "flapsim/vpm/reproject.hpp"
#include "flapsim/vpm/stencil.hpp"

namespace flapsim::vpm {

namespace {

// Williamson (1980) low-storage RK3: q <- A_s q + dt f(y); y <- y + B_s q.
constexpr double kA[3] = {0.0, -5.0 / 9.0, -153.0 / 128.0};
constexpr double kB[3] = {1.0 / 3.0, 15.0 / 16.0, 8.0 / 15.0};

std::array<bool, 3> periodic_of(const VpmOptions& o) {
  return {o.bc[0] == Boundary::Periodic, o.bc[1] == Boundary::Periodic,
          o.bc[2] == Boundary::Periodic};
}

const VpmOptions& validated(const VpmOptions& o) {
  auto bad = [](const std::string& what) { throw InputError("vpm options", what); };
  if (!(o.grid.h > 0)) bad("grid spacing h must be positive");
  for (int a = 0; a < 3; ++a) {
    if (o.bc[a] == Boundary::Unbounded && o.grid.n[a] < 8)
      bad("an unbounded axis needs at least 8 nodes (axis " + std::to_string(a) + ")");
    if (o.grid.n[a] < 1) bad("every axis needs nodes");
  }
  if (o.nu < 0) bad("viscosity nu must be >= 0");
  if (o.remesh_interval < 1) bad("remesh_interval must be >= 1");
  if (o.reproject && o.reproject_interval < 1) bad("reproject_interval must be >= 1");
  if (o.filter_interval < 1) bad("filter_interval must be >= 1");
  if (!(o.filter_sigma >= 0 && o.filter_sigma <= 1)) bad("filter_sigma must lie in [0, 1]");
  if (!(o.drop_threshold >= 0 && o.drop_threshold < 1)) bad("drop_threshold must lie in [0, 1)");
  if (!(o.lcfl_limit > 0) || !(o.lcfl_blowup >= o.lcfl_limit))
    bad("need 0 < lcfl_limit <= lcfl_blowup");
  if (o.outflow.enabled) {
    if (o.bc[0] != Boundary::Unbounded) bad("the outflow zone needs an unbounded X axis");
    if (!(o.outflow.length > 0) || o.outflow.length > o.grid.h * (o.grid.n[0] - 1))
      bad("outflow length must be positive and fit in the grid");
    if (!(o.outflow.rate >= 0)) bad("outflow rate must be >= 0");
  }
  return o;
}

PoissonOptions poisson_options(const VpmOptions& o) {
  PoissonOptions po;
  po.bc = o.bc;
  po.kernel = o.green;
  po.eps_over_h = o.eps_over_h;
  po.planner = o.planner;
  return po;
}

}  // namespace

struct VpmSolver::Impl {
  VpmOptions opt;
  std::array<bool, 3> periodic;
  bool fully_unbounded;
  PoissonSolver poisson;
  Interpolator interp;
  Stencils st;
  Particles p;
  std::array<std::vector<double>, 3> qx, qa, up, rp;
  VectorField omega_w, u_w, rhs;        // wake vorticity, velocity (no u_inf), scratch
  VectorField omega_b, u_b, omega_sum;  // bound vorticity, its velocity, wake + bound
  bool has_bound = false, bound_valid = false, wake_valid = false, diag_valid = false;
  // True while particle q sits exactly on node node_of[q] (after remeshing, until the particles
  // move or change): then M2P at the particles is a plain read of the nodal values (M4' and M6'
  // interpolate: W(0) = 1, W(+-1, +-2, ...) = 0).
  bool on_nodes = false;
  std::vector<std::size_t> node_of;
  std::vector<double> scratch;
  std::vector<char> keep;  // post_advection: particle still inside the grid
  std::vector<double> f6;  // stage velocity (no u_inf) and rhs interleaved per node (6 values)
  ScalarField div_scratch, phi_scratch;
  double t = 0.0;
  long nstep = 0;
  long cfl_violations = 0;
  Diagnostics diag;
  Vec3 tot_dropped = Vec3::Zero(), tot_outflow = Vec3::Zero(), tot_lost = Vec3::Zero();

  explicit Impl(const VpmOptions& o)
      : opt(validated(o)),
        periodic(periodic_of(o)),
        fully_unbounded(!periodic[0] && !periodic[1] && !periodic[2]),
        poisson(o.grid, poisson_options(o)),
        interp(o.grid, periodic, o.kernel),
        st(o.grid, periodic) {
    omega_w = make_vector_field(opt.grid);
    u_w = make_vector_field(opt.grid);
    rhs = make_vector_field(opt.grid);
  }

  void check_inside(const Vec3& x, const char* what) const {
    const std::array<double, 3> xa{x[0], x[1], x[2]};
    if (!interp.inside(xa)) {
      std::ostringstream os;
      os << what << ": point (" << x[0] << ", " << x[1] << ", " << x[2]
         << ") m lies outside the grid's interpolation region";
      throw std::invalid_argument(os.str());
    }
  }

  void ensure_wake() {
    if (wake_valid) return;
    interp.p2m(p, omega_w);
    poisson.velocity(omega_w, u_w);
    wake_valid = true;
  }

  void ensure_bound() {
    if (!has_bound || bound_valid) return;
    if (u_b.c[0].size() != opt.grid.size()) u_b = make_vector_field(opt.grid);
    poisson.velocity(omega_b, u_b);
    bound_valid = true;
  }

  // Adds the Gaussian-spread (eps > 0) or kernel-interpolated (eps = 0) strengths to acc (1/s).
  void deposit(const std::vector<Vec3>& x, const std::vector<Vec3>& alpha, double eps,
               VectorField& acc) {
    FLAPSIM_CHECK(x.size() == alpha.size(), "one strength per point");
    FLAPSIM_CHECK(eps >= 0 && std::isfinite(eps), "smoothing must be >= 0");
    const Grid& g = opt.grid;
    for (const Vec3& xi : x) check_inside(xi, "vorticity source");
    if (eps == 0.0) {
      Particles q;
      q.reserve(x.size());
      for (std::size_t i = 0; i < x.size(); ++i)
        q.push({x[i][0], x[i][1], x[i][2]}, {alpha[i][0], alpha[i][1], alpha[i][2]},
               g.h * g.h * g.h);
      interp.p2m(q, acc, true);
      return;
    }
    const double inv_h3 = 1.0 / (g.h * g.h * g.h);
    const double rc = 3.0 * eps;
    std::vector<std::pair<std::size_t, double>> nodes;
    for (std::size_t q = 0; q < x.size(); ++q) {
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        lo[a] = static_cast<int>(std::ceil((x[q][a] - rc - g.origin[a]) / g.h));
        hi[a] = static_cast<int>(std::floor((x[q][a] + rc - g.origin[a]) / g.h));
        if (!periodic[a]) {
          lo[a] = std::max(lo[a], 0);
          hi[a] = std::min(hi[a], g.n[a] - 1);
        }
      }
      nodes.clear();
      double wsum = 0.0;
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int i = lo[0]; i <= hi[0]; ++i) {
            const Vec3 d = g.origin + g.h * Vec3(i, j, k) - x[q];
            const double r2 = d.squaredNorm();
            if (r2 > rc * rc) continue;
            const double w = std::exp(-r2 / (eps * eps));
            auto wrap = [](int v, int n) { return ((v % n) + n) % n; };
            const int ii = periodic[0] ? wrap(i, g.n[0]) : i;
            const int jj = periodic[1] ? wrap(j, g.n[1]) : j;
            const int kk = periodic[2] ? wrap(k, g.n[2]) : k;
            nodes.emplace_back(g.index(ii, jj, kk), w);
            wsum += w;
          }
      if (wsum <= 0) continue;
      for (const auto& [id, w] : nodes)
        for (int c = 0; c < 3; ++c) acc.c[c][id] += alpha[q][c] * w / wsum * inv_h3;
    }
  }

  // Replaces the particles by one per node of omega (alpha = omega h^3), dropping nodes with
  // |omega| <= threshold * max|omega| (and zero nodes); dropped nodes are zeroed in omega.
  void particles_from_grid(VectorField& omega, double threshold, Vec3& dropped,
                           double& dropped_abs) {
    const Grid& g = opt.grid;
    const int n0 = g.n[0], n1 = g.n[1], n2 = g.n[2];
    const double dv = g.h * g.h * g.h;
    std::vector<double> smax(n2, 0.0);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n2; ++k) {
      double m = 0.0;
      const std::size_t b = g.index(0, 0, k), e = b + std::size_t(n0) * n1;
      for (std::size_t id = b; id < e; ++id) {
        const double w2 = omega.c[0][id] * omega.c[0][id] + omega.c[1][id] * omega.c[1][id] +
                          omega.c[2][id] * omega.c[2][id];
        m = std::max(m, w2);
      }
      smax[k] = m;
    }
    double m2 = 0.0;
    for (double v : smax) m2 = std::max(m2, v);
    const double thr2 = threshold * threshold * m2;
    std::vector<std::size_t> count(n2 + 1, 0);
    std::vector<std::array<double, 4>> sdrop(n2, {0, 0, 0, 0});
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n2; ++k) {
      std::size_t c = 0;
      const std::size_t b = g.index(0, 0, k), e = b + std::size_t(n0) * n1;
      for (std::size_t id = b; id < e; ++id) {
        const double w2 = omega.c[0][id] * omega.c[0][id] + omega.c[1][id] * omega.c[1][id] +
                          omega.c[2][id] * omega.c[2][id];
        if (w2 > thr2 && w2 > 0) ++c;
      }
      count[k + 1] = c;
    }
    for (int k = 0; k < n2; ++k) count[k + 1] += count[k];
    p.resize(count[n2]);
    node_of.resize(count[n2]);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n2; ++k) {
      std::size_t q = count[k];
      std::array<double, 4> dr{0, 0, 0, 0};
      for (int j = 0; j < n1; ++j)
        for (int i = 0; i < n0; ++i) {
          const std::size_t id = g.index(i, j, k);
          const double w0 = omega.c[0][id], w1 = omega.c[1][id], w2c = omega.c[2][id];
          const double w2 = w0 * w0 + w1 * w1 + w2c * w2c;
          if (w2 > thr2 && w2 > 0) {
            p.x[0][q] = g.origin[0] + g.h * i;
            p.x[1][q] = g.origin[1] + g.h * j;
            p.x[2][q] = g.origin[2] + g.h * k;
            p.alpha[0][q] = w0 * dv;
            p.alpha[1][q] = w1 * dv;
            p.alpha[2][q] = w2c * dv;
            p.vol[q] = dv;
            node_of[q] = id;
            ++q;
          } else if (w2 > 0) {
            dr[0] += w0 * dv;
            dr[1] += w1 * dv;
            dr[2] += w2c * dv;
            dr[3] += std::sqrt(w2) * dv;
            omega.c[0][id] = omega.c[1][id] = omega.c[2][id] = 0.0;
          }
        }
      sdrop[k] = dr;
    }
    for (int k = 0; k < n2; ++k) {
      for (int c = 0; c < 3; ++c) dropped[c] += sdrop[k][c];
      dropped_abs += sdrop[k][3];
    }
    on_nodes = true;
  }

  void fill_diagnostics(Diagnostics& d) {
    ensure_wake();
    field_diagnostics(opt.grid, st, omega_w, u_w, fully_unbounded, d);
    d.step = nstep;
    d.t = t;
    d.particles = p.size();
    d.cfl_violations = cfl_violations;
    if (!std::isfinite(d.max_vorticity) || !std::isfinite(d.kinetic_energy) ||
        !std::isfinite(d.enstrophy))
      throw RunError(nstep, "vorticity", "non-finite vorticity or energy on the grid");
  }

  void reproject(VectorField& w) {
    if (opt.reprojection == ReprojectionMethod::Curl) {
      reproject_curl(poisson, st, w, opt.reproject_iterations, u_w, rhs, omega_sum);
    } else {
      reproject_gradient(poisson, st, w, div_scratch, phi_scratch);
    }
  }

  void invalidate() {
    wake_valid = false;
    diag_valid = false;
  }

  // M2P of the stage velocity and right-hand side (f6, interleaved) at the particles into up, rp.
  void m2p_stage() {
    const std::size_t np = p.size();
    if (on_nodes) {
      FLAPSIM_CHECK(node_of.size() == np, "vpm: particle-node map out of date");
      const long long n = static_cast<long long>(np);
      const std::size_t* nd = node_of.data();
      const double* f = f6.data();
      double* u0 = up[0].data();
      double* u1 = up[1].data();
      double* u2 = up[2].data();
      double* r0 = rp[0].data();
      double* r1 = rp[1].data();
      double* r2 = rp[2].data();
#pragma omp parallel for schedule(static)
      for (long long q = 0; q < n; ++q) {
        const double* v = f + 6 * nd[q];
        u0[q] = v[0];
        u1[q] = v[1];
        u2[q] = v[2];
        r0[q] = v[3];
        r1[q] = v[4];
        r2[q] = v[5];
      }
      return;
    }
    interp.m2p_interleaved(
        f6.data(), 6, {p.x[0].data(), p.x[1].data(), p.x[2].data()}, np,
        {up[0].data(), up[1].data(), up[2].data(), rp[0].data(), rp[1].data(), rp[2].data()});
  }

  // One RK stage's right-hand side: velocity (u_w, no u_inf) and rhs on the grid from the
  // current particles (+ bound vorticity). Returns max|grad u|.
  double stage_fields(int s) {
    if (s == 0 && wake_valid) {
      if (has_bound) {
        ensure_bound();
        for (int c = 0; c < 3; ++c) {
          auto& u = u_w.c[c];
          const auto& b = u_b.c[c];
          const long long N = static_cast<long long>(u.size());
#pragma omp parallel for schedule(static)
          for (long long i = 0; i < N; ++i) u[i] += b[i];
        }
      }
    } else {
      interp.p2m(p, omega_w);
      if (has_bound) {
        if (omega_sum.c[0].size() != opt.grid.size()) omega_sum = make_vector_field(opt.grid);
        for (int c = 0; c < 3; ++c) {
          const long long N = static_cast<long long>(omega_w.c[c].size());
#pragma omp parallel for schedule(static)
          for (long long i = 0; i < N; ++i) omega_sum.c[c][i] = omega_w.c[c][i] + omega_b.c[c][i];
        }
        poisson.velocity(omega_sum, u_w);
      } else {
        poisson.velocity(omega_w, u_w);
      }
    }
    wake_valid = false;  // u_w now holds the stage velocity
    return st.stretching_diffusion_interleaved(u_w, omega_w, opt.nu, f6);
  }

  const Diagnostics& step(double dt) {
    FLAPSIM_CHECK(dt > 0 && std::isfinite(dt), "time step must be positive");
    const long this_step = nstep + 1;
    const std::size_t np = p.size();
    for (int c = 0; c < 3; ++c) {  // (the first stage overwrites qx, qa: A_1 = 0)
      qx[c].resize(np);
      qa[c].resize(np);
      up[c].resize(np);
      rp[c].resize(np);
    }
    double max_grad = 0.0;
    for (int s = 0; s < 3; ++s) {
      const double g = stage_fields(s);
      if (!std::isfinite(g))
        throw RunError(this_step, "velocity gradient",
                       "non-finite at RK stage " + std::to_string(s + 1));
      max_grad = std::max(max_grad, g);
      if (dt * g > opt.lcfl_blowup) {
        std::ostringstream os;
        os << "dt*max|grad u| = " << dt * g << " exceeds the blow-up limit " << opt.lcfl_blowup;
        throw RunError(this_step, "Lagrangian CFL", os.str());
      }
      m2p_stage();
      on_nodes = false;  // the update below moves the particles
      const double A = kA[s], B = kB[s];
      const long long n = static_cast<long long>(np);
      const bool first = s == 0;  // A = 0: q = dt f (the same values as 0 q + dt f with q = 0)
#pragma omp parallel              // one parallel region (and barrier) for the three components
      for (int c = 0; c < 3; ++c) {
        const double uinf = opt.u_inf[c];
        double* x = p.x[c].data();
        double* al = p.alpha[c].data();
        double* qxc = qx[c].data();
        double* qac = qa[c].data();
        const double* u = up[c].data();
        const double* r = rp[c].data();
        const double* v = p.vol.data();
#pragma omp for schedule(static) nowait
        for (long long q = 0; q < n; ++q) {
          qxc[q] = first ? dt * (u[q] + uinf) : A * qxc[q] + dt * (u[q] + uinf);
          x[q] += B * qxc[q];
          qac[q] = first ? dt * v[q] * r[q] : A * qac[q] + dt * v[q] * r[q];
          al[q] += B * qac[q];
        }
      }
    }
    t += dt;
    nstep = this_step;
    Diagnostics d;
    d.max_grad_u = max_grad;
    d.lcfl = dt * max_grad;
    if (d.lcfl > opt.lcfl_limit) ++cfl_violations;

    // Outflow zone and particles that left the grid.
    post_advection(dt, d);

    // Remeshing, regularisation, reprojection.
    const bool do_filter =
        opt.regularisation == Regularisation::Filter && nstep % opt.filter_interval == 0;
    const bool do_reproj = opt.reproject && nstep % opt.reproject_interval == 0;
    const bool do_remesh = nstep % opt.remesh_interval == 0 || do_filter || do_reproj;
    interp.p2m(p, omega_w);
    if (opt.outflow.enabled && opt.outflow.rate > 0) outflow_closure(dt, do_remesh, d);
    if (do_remesh) {
      if (do_filter && opt.filter_sigma > 0) st.filter4(omega_w, opt.filter_sigma, scratch);
      if (do_reproj) reproject(omega_w);
      particles_from_grid(omega_w, opt.drop_threshold, d.dropped_vorticity, d.dropped_abs);
      tot_dropped += d.dropped_vorticity;
    }
    d.remeshed = do_remesh;
    d.filtered = do_filter;
    d.reprojected = do_reproj;
    poisson.velocity(omega_w, u_w);
    wake_valid = true;
    has_bound = false;
    bound_valid = false;
    fill_diagnostics(d);
    diag = d;
    diag_valid = true;
    return diag;
  }

  // The particle damping alpha_p *= f(x_p) of the outflow zone makes omega non-solenoidal
  // (div(f omega) = grad f . omega), and the next reprojection then re-closes the cut vortex
  // lines with a global correction (vorticity of the opposite sign spread over the grid).
  // Damping the velocity instead, omega <- curl(f u) = f omega + grad f x u, keeps
  // div omega = f div omega + grad f . (omega - curl u) ~ 0, with a closure term grad f x u that
  // lives in the zone only. Here it is added to the nodal vorticity (u: the last stage's
  // velocity with the free stream; grad f = df/dx e_x), and, without a remesh this step, as
  // particles at the nodes. It counts (negatively) in the outflow-removed vorticity.
  void outflow_closure(double dt, bool remeshing, Diagnostics& d) {
    const Grid& g = opt.grid;
    const double L = opt.outflow.length, x_end = g.origin[0] + L;
    const double dv = g.h * g.h * g.h;
    const int n0 = g.n[0], n1 = g.n[1], n2 = g.n[2];
    int i_end = 0;  // nodes i < i_end lie inside the zone
    while (i_end < n0 && g.origin[0] + g.h * i_end < x_end) ++i_end;
    std::vector<double> dfdx(i_end, 0.0);
    for (int i = 0; i < i_end; ++i) {
      const double depth = std::min((x_end - (g.origin[0] + g.h * i)) / L, 1.0);
      const double sn = std::sin(0.5 * kPi * depth);
      const double f = std::exp(-dt * opt.outflow.rate * sn * sn);
      dfdx[i] = f * dt * opt.outflow.rate * (0.5 * kPi / L) * std::sin(kPi * depth);
    }
    const double uy = opt.u_inf[1], uz = opt.u_inf[2];
    std::vector<std::array<double, 3>> slab(n2, {0, 0, 0});
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n2; ++k) {
      std::array<double, 3> acc{0, 0, 0};
      for (int j = 0; j < n1; ++j)
        for (int i = 0; i < i_end; ++i) {
          const std::size_t id = g.index(i, j, k);
          // grad f x u = (0, -df/dx u_z, df/dx u_y)
          const double cy = -dfdx[i] * (u_w.c[2][id] + uz), cz = dfdx[i] * (u_w.c[1][id] + uy);
          omega_w.c[1][id] += cy;
          omega_w.c[2][id] += cz;
          acc[1] += cy * dv;
          acc[2] += cz * dv;
        }
      slab[k] = acc;
    }
    Vec3 added = Vec3::Zero();
    for (int k = 0; k < n2; ++k)
      for (int c = 0; c < 3; ++c) added[c] += slab[k][c];
    if (!remeshing) {
      for (int k = 0; k < n2; ++k)
        for (int j = 0; j < n1; ++j)
          for (int i = 0; i < i_end; ++i) {
            const std::size_t id = g.index(i, j, k);
            const double cy = -dfdx[i] * (u_w.c[2][id] + uz), cz = dfdx[i] * (u_w.c[1][id] + uy);
            if (cy == 0.0 && cz == 0.0) continue;
            const Vec3 x = g.node(i, j, k);
            p.push({x[0], x[1], x[2]}, {0.0, cy * dv, cz * dv}, dv);
          }
      on_nodes = false;
    }
    d.outflow_removed -= added;
    tot_outflow -= added;
  }

  void post_advection(double dt, Diagnostics& d) {
    const std::size_t np = p.size();
    const Grid& g = opt.grid;
    if (opt.outflow.enabled && opt.outflow.rate > 0) {
      const double x_end = g.origin[0] + opt.outflow.length;
      Vec3 removed = Vec3::Zero();
      for (std::size_t q = 0; q < np; ++q) {
        const double depth = (x_end - p.x[0][q]) / opt.outflow.length;
        if (depth <= 0) continue;
        const double dd = std::min(depth, 1.0);
        const double s = std::sin(0.5 * kPi * dd);
        const double f = std::exp(-dt * opt.outflow.rate * s * s);
        for (int c = 0; c < 3; ++c) {
          removed[c] += (1.0 - f) * p.alpha[c][q];
          p.alpha[c][q] *= f;
        }
      }
      d.outflow_removed = removed;
      tot_outflow += removed;
    }
    // Periodic wrap; deletion of particles whose support leaves an unbounded edge. A parallel
    // pass wraps and flags; the (serial, order-keeping) compaction runs only if some left.
    const long long n = static_cast<long long>(np);
    keep.resize(np);
    bool finite = true;
    long long left = 0;
#pragma omp parallel for schedule(static) reduction(&& : finite) reduction(+ : left)
    for (long long q = 0; q < n; ++q) {
      if (!std::isfinite(p.x[0][q] + p.x[1][q] + p.x[2][q] + p.alpha[0][q] + p.alpha[1][q] +
                         p.alpha[2][q]))
        finite = false;
      std::array<double, 3> x{p.x[0][q], p.x[1][q], p.x[2][q]};
      for (int a = 0; a < 3; ++a) {
        x[a] = interp.wrap(a, x[a]);
        p.x[a][q] = x[a];
      }
      keep[q] = interp.inside(x);
      if (!keep[q]) ++left;
    }
    if (!finite) throw RunError(nstep, "particles", "non-finite position or strength");
    std::size_t w = np;
    Vec3 lost = Vec3::Zero();
    if (left > 0) {
      w = 0;
      for (std::size_t q = 0; q < np; ++q) {
        if (!keep[q]) {
          for (int c = 0; c < 3; ++c) lost[c] += p.alpha[c][q];
          continue;
        }
        for (int a = 0; a < 3; ++a) {
          p.x[a][w] = p.x[a][q];
          p.alpha[a][w] = p.alpha[a][q];
        }
        p.vol[w] = p.vol[q];
        ++w;
      }
    }
    if (w != np) p.resize(w);
    d.boundary_lost = lost;
    tot_lost += lost;
  }
};

VpmSolver::VpmSolver(const VpmOptions& options) : impl_(std::make_unique<Impl>(options)) {}
VpmSolver::~VpmSolver() = default;

void VpmSolver::add_particles(const std::vector<Vec3>& x_D, const std::vector<Vec3>& alpha,
                              double smoothing) {
  Impl& m = *impl_;
  FLAPSIM_CHECK(x_D.size() == alpha.size(), "add_particles: one strength per point");
  const Grid& g = m.opt.grid;
  m.on_nodes = false;
  if (smoothing == 0.0) {
    for (const Vec3& x : x_D) m.check_inside(x, "add_particles");
    for (std::size_t i = 0; i < x_D.size(); ++i)
      m.p.push({x_D[i][0], x_D[i][1], x_D[i][2]}, {alpha[i][0], alpha[i][1], alpha[i][2]},
               g.h * g.h * g.h);
  } else {
    VectorField acc = make_vector_field(g);
    m.deposit(x_D, alpha, smoothing, acc);
    const double dv = g.h * g.h * g.h;
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          const std::size_t id = g.index(i, j, k);
          if (acc.c[0][id] == 0 && acc.c[1][id] == 0 && acc.c[2][id] == 0) continue;
          const Vec3 x = g.node(i, j, k);
          m.p.push({x[0], x[1], x[2]}, {acc.c[0][id] * dv, acc.c[1][id] * dv, acc.c[2][id] * dv},
                   dv);
        }
  }
  m.invalidate();
}

void VpmSolver::add_vorticity_field(const VectorField& omega) {
  Impl& m = *impl_;
  const Grid& g = m.opt.grid;
  for (int c = 0; c < 3; ++c)
    FLAPSIM_CHECK(omega.c[c].size() == g.size(), "add_vorticity_field: field size != grid size");
  // Add to the current nodal vorticity so that existing particles are merged (a remesh).
  m.interp.p2m(m.p, m.omega_w);
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < g.size(); ++i) m.omega_w.c[c][i] += omega.c[c][i];
  Vec3 dropped = Vec3::Zero();
  double dabs = 0.0;
  m.particles_from_grid(m.omega_w, m.opt.drop_threshold, dropped, dabs);
  m.tot_dropped += dropped;
  m.invalidate();
}

void VpmSolver::set_bound_vorticity(const std::vector<Vec3>& x_D, const std::vector<Vec3>& alpha,
                                    double smoothing) {
  Impl& m = *impl_;
  m.omega_b = make_vector_field(m.opt.grid);
  m.deposit(x_D, alpha, smoothing, m.omega_b);
  m.has_bound = true;
  m.bound_valid = false;
}

void VpmSolver::clear_bound_vorticity() {
  impl_->has_bound = false;
  impl_->bound_valid = false;
}

void VpmSolver::sample_velocity(const std::vector<Vec3>& x_D, std::vector<Vec3>& u_D,
                                Include include) {
  Impl& m = *impl_;
  for (const Vec3& x : x_D) m.check_inside(x, "sample_velocity");
  m.ensure_wake();
  const bool with_bound = include == Include::All && m.has_bound;
  if (with_bound) m.ensure_bound();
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

const Diagnostics& VpmSolver::step(double dt) { return impl_->step(dt); }

const Diagnostics& VpmSolver::diagnostics() {
  Impl& m = *impl_;
  if (!m.diag_valid) {
    Diagnostics d;
    m.fill_diagnostics(d);
    m.diag = d;
    m.diag_valid = true;
  }
  return m.diag;
}

const VpmOptions& VpmSolver::options() const { return impl_->opt; }
const Grid& VpmSolver::grid() const { return impl_->opt.grid; }
double VpmSolver::time() const { return impl_->t; }
long VpmSolver::step_count() const { return impl_->nstep; }
long VpmSolver::cfl_violations() const { return impl_->cfl_violations; }
const Particles& VpmSolver::particles() const { return impl_->p; }

void VpmSolver::set_particles(const Particles& p) {
  impl_->p = p;
  impl_->on_nodes = false;
  impl_->invalidate();
}

const VectorField& VpmSolver::vorticity() {
  impl_->ensure_wake();
  return impl_->omega_w;
}

const VectorField& VpmSolver::wake_velocity() {
  impl_->ensure_wake();
  return impl_->u_w;
}

void VpmSolver::q_criterion(ScalarField& q) {
  impl_->ensure_wake();
  impl_->st.q_criterion(impl_->u_w, q);
}

void VpmSolver::reproject_now() {
  Impl& m = *impl_;
  m.interp.p2m(m.p, m.omega_w);
  m.reproject(m.omega_w);
  Vec3 dropped = Vec3::Zero();
  double dabs = 0.0;
  m.particles_from_grid(m.omega_w, m.opt.drop_threshold, dropped, dabs);
  m.tot_dropped += dropped;
  m.invalidate();
}

Vec3 VpmSolver::total_dropped() const { return impl_->tot_dropped; }
Vec3 VpmSolver::total_outflow_removed() const { return impl_->tot_outflow; }
Vec3 VpmSolver::total_boundary_lost() const { return impl_->tot_lost; }
PoissonSolver& VpmSolver::poisson_solver() { return impl_->poisson; }

}  // namespace flapsim::vpm
