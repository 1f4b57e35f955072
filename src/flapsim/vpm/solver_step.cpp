// The time step of VpmSolver (solver.hpp): three stages of Williamson's low-storage RK3 on
// eq. 2-3, each stage P2M -> omega (+ bound vorticity) -> u = Poisson velocity -> rhs =
// (grad u).omega + nu lap omega -> M2P at the particles -> dx_p/dt = u + u_inf,
// dalpha_p/dt = V_p rhs; then outflow and edges (solver_outflow.cpp), remeshing, filter and
// reprojection (solver_remesh.cpp), the velocity of the new wake and the diagnostics.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/core/fault.hpp"
#include "flapsim/vpm/solver_impl.hpp"

namespace flapsim::vpm {

namespace {

// Williamson (1980) low-storage RK3: q <- A_s q + dt f(y); y <- y + B_s q.
constexpr double kA[3] = {0.0, -5.0 / 9.0, -153.0 / 128.0};
constexpr double kB[3] = {1.0 / 3.0, 15.0 / 16.0, 8.0 / 15.0};

}  // namespace

const Diagnostics& VpmSolver::Impl::step(double dt) {
  FLAPSIM_CHECK(dt > 0 && std::isfinite(dt), "time step must be positive");
  ScopedTime st_step(times.step);
  const long this_step = nstep + 1;
  const std::size_t np = p.size();
  if (np > 0 && fault::inject("particles")) p.alpha[0][0] = std::nan("");  // tests (core/fault)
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
    {
      ScopedTime st_(times.m2p);
      m2p_stage();
    }
    n_on_nodes = 0;  // the update below moves the particles
    omega_is_prefix = false;
    ScopedTime st_(times.rk_update);
    const double A = kA[s], B = kB[s];
    const long long n = static_cast<long long>(np);
    const bool first = s == 0;  // A = 0: q = dt f (the same values as 0 q + dt f with q = 0)
#pragma omp parallel            // one parallel region (and barrier) for the three components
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
  {
    ScopedTime st_(times.p2m);
    interp.p2m(p, omega_w);
  }
  if (opt.outflow.enabled && opt.outflow.rate > 0) outflow_closure(dt, do_remesh, d);
  if (do_remesh) {
    if (do_filter && opt.filter_sigma > 0) {
      ScopedTime st_(times.filter);
      st.filter4(omega_w, opt.filter_sigma, scratch);
    }
    if (do_reproj) {
      ScopedTime st_(times.reproject);
      reproject(omega_w);
    }
    ScopedTime st_(times.remesh);
    particles_from_grid(omega_w, opt.drop_threshold, d.dropped_vorticity, d.dropped_abs);
    tot_dropped += d.dropped_vorticity;
  }
  d.remeshed = do_remesh;
  d.filtered = do_filter;
  d.reprojected = do_reproj;
  {
    ScopedTime st_(times.wake_solve);
    poisson.velocity(omega_w, u_w);
  }
  wake_valid = true;
  has_bound = false;
  bound_valid = false;
  fill_diagnostics(d);
  diag = d;
  diag_valid = true;
  return diag;
}

// One RK stage's right-hand side: velocity (u_w, no u_inf) and rhs on the grid from the
// current particles (+ bound vorticity). Returns max|grad u|.
double VpmSolver::Impl::stage_fields(int s) {
  if (s == 0 && wake_valid) {
    if (has_bound) {
      ensure_bound();
      ScopedTime st_(times.stage_solve);  // (the stage's solve is the sum u_w + u_b)
      for (int c = 0; c < 3; ++c) {
        auto& u = u_w.c[c];
        const auto& b = u_b.c[c];
        const long long N = static_cast<long long>(u.size());
#pragma omp parallel for schedule(static)
        for (long long i = 0; i < N; ++i) u[i] += b[i];
      }
    }
  } else {
    {
      ScopedTime st_(times.p2m);
      if (s == 0 && omega_is_prefix && n_on_nodes <= p.size()) {
        // omega_w is the nodal vorticity of the remeshed particles: add the ones after them.
        tail_particles(n_on_nodes, tail);
        interp.p2m(tail, omega_w, true);
      } else {
        interp.p2m(p, omega_w);
      }
      omega_is_prefix = false;
    }
    ScopedTime st_(times.stage_solve);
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
  ScopedTime st_(times.stretching);
  return st.stretching_diffusion_interleaved(u_w, omega_w, opt.nu, f6);
}

// M2P of the stage velocity and right-hand side (f6, interleaved) at the particles into up, rp.
void VpmSolver::Impl::m2p_stage() {
  const std::size_t np = p.size();
  const std::size_t n_on = std::min(n_on_nodes, np);
  if (n_on > 0) {
    FLAPSIM_CHECK(node_of.size() >= n_on, "vpm: particle-node map out of date");
    const long long n = static_cast<long long>(n_on);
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
  }
  if (n_on == np) return;
  const std::size_t o = n_on;  // the particles after those on nodes: interpolated
  interp.m2p_interleaved(f6.data(), 6, {p.x[0].data() + o, p.x[1].data() + o, p.x[2].data() + o},
                         np - o,
                         {up[0].data() + o, up[1].data() + o, up[2].data() + o, rp[0].data() + o,
                          rp[1].data() + o, rp[2].data() + o});
}

// Particles [first, size) of p into out (their positions, strengths and volumes).
void VpmSolver::Impl::tail_particles(std::size_t first, Particles& out) const {
  const std::size_t n = p.size() - first;
  out.resize(n);
  for (int a = 0; a < 3; ++a) {
    std::copy(p.x[a].begin() + first, p.x[a].end(), out.x[a].begin());
    std::copy(p.alpha[a].begin() + first, p.alpha[a].end(), out.alpha[a].begin());
  }
  std::copy(p.vol.begin() + first, p.vol.end(), out.vol.begin());
}

}  // namespace flapsim::vpm
