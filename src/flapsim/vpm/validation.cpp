#include "flapsim/vpm/validation.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/vortex_flows.hpp"

namespace flapsim::vpm {

namespace {

// Circulation of a ring about the z axis through c: sum of omega_y h^2 over the node plane
// y = c_y (nearest), x > c_x (trapezoidal rule, spectrally accurate for the Gaussian core).
double ring_circulation(const Grid& g, const VectorField& w, const Vec3& c) {
  const int j0 = static_cast<int>(std::lround((c[1] - g.origin[1]) / g.h));
  double s = 0.0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int i = 0; i < g.n[0]; ++i)
      if (g.origin[0] + g.h * i > c[0]) s += w.c[1][g.index(i, j0, k)];
  return s * g.h * g.h;
}

double slope(const std::vector<double>& t, const std::vector<double>& z) {
  const double m = static_cast<double>(t.size());
  double st = 0, sz = 0, stt = 0, stz = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sz += z[i];
    stt += t[i] * t[i];
    stz += t[i] * z[i];
  }
  return (m * stz - st * sz) / (m * stt - st * st);
}

}  // namespace

RingResult run_vortex_ring(const RingCase& c, const StepObserver& obs) {
  FLAPSIM_CHECK(c.n >= 16 && c.R > 0 && c.a > 0 && c.dt > 0, "bad ring case");
  RingResult r;
  r.speed_reference = saffman_gaussian_speed(c.gamma, c.R, c.a);
  VpmOptions o = c.base;
  const double margin = 3.0 * c.a + 0.15 * c.R;  // the core Gaussian is 1e-4 of its peak at 3a
  const double Lx = 2.0 * (c.R + margin);
  o.grid.h = Lx / c.n;
  // Along the axis: the travel, or (moving frame) room for the ring's slow drift and for the
  // free stream not to carry the core's tails out of the box.
  const double Lz = 2.0 * margin + (c.moving_frame ? 0.5 * c.R : c.travel * c.R);
  o.grid.n = {c.n, c.n, static_cast<int>(std::ceil(Lz / o.grid.h)) + 1};
  o.grid.origin = Vec3(-0.5 * Lx, -0.5 * Lx, c.moving_frame ? -margin - 0.25 * c.R : -margin);
  o.nu = c.nu;
  o.u_inf = c.moving_frame ? Vec3(0, 0, -r.speed_reference) : Vec3::Zero();
  r.a_over_h = c.a / o.grid.h;
  VpmSolver s(o);
  RingSpec rs;
  rs.R = c.R;
  rs.a = c.a;
  rs.gamma = c.gamma;
  s.add_vorticity_field(gaussian_ring(o.grid, rs));
  const Diagnostics d0 = s.diagnostics();
  const double gamma0 = ring_circulation(o.grid, s.vorticity(), Vec3::Zero());
  std::vector<double> ts{0.0},
      zs{ring_axial_position(o.grid, s.vorticity(), Vec3::Zero(), Vec3::UnitZ())};
  const long nsteps = std::lround(c.travel * c.R / r.speed_reference / c.dt);
  if (obs) obs(s, d0);
  for (long i = 0; i < nsteps; ++i) {
    const Diagnostics& d = s.step(c.dt);
    r.max_lcfl = std::max(r.max_lcfl, d.lcfl);
    ts.push_back(d.t);
    // Axial position in the fluid's frame: grid position minus the frame's drift u_inf t.
    zs.push_back(ring_axial_position(o.grid, s.vorticity(), Vec3::Zero(), Vec3::UnitZ()) -
                 o.u_inf[2] * d.t);
    if (obs) obs(s, d);
  }
  const Diagnostics& d1 = s.diagnostics();
  r.steps = nsteps;
  r.speed_measured = slope(ts, zs);
  r.rel_error = r.speed_measured / r.speed_reference - 1.0;
  const Vec3 xc(0, 0, 0);
  r.circulation_rel_change = std::fabs(ring_circulation(o.grid, s.vorticity(), xc) / gamma0 - 1.0);
  r.impulse_rel_change = (d1.linear_impulse - d0.linear_impulse).norm() / d0.linear_impulse.norm();
  r.energy_rel_change = d1.kinetic_energy / d0.kinetic_energy - 1.0;
  return r;
}

DiffusionResult run_diffusion(const DiffusionCase& c, const StepObserver& obs) {
  DiffusionResult r;
  VpmOptions o = c.base;
  o.grid.h = c.L / c.n;
  o.grid.n = {c.n, c.n, c.nz};
  o.grid.origin = Vec3(-0.5 * c.L, -0.5 * c.L, 0.0);
  o.bc = {Boundary::Unbounded, Boundary::Unbounded, Boundary::Periodic};
  o.nu = c.nu;
  VpmSolver s(o);
  s.add_vorticity_field(lamb_oseen_column(o.grid, 0.0, 0.0, c.gamma, c.sigma0));
  if (obs) obs(s, s.diagnostics());
  const long nsteps = std::lround(c.t_end / c.dt);
  for (long i = 0; i < nsteps; ++i) {
    const Diagnostics& d = s.step(c.dt);
    if (obs) obs(s, d);
  }
  r.steps = nsteps;
  const double t = s.time();
  const double sigma = std::sqrt(c.sigma0 * c.sigma0 + 4.0 * c.nu * t);
  r.peak_reference = lamb_oseen_omega(c.gamma, sigma, 0.0);
  r.peak_measured = s.diagnostics().max_vorticity;
  r.peak_rel_error = r.peak_measured / r.peak_reference - 1.0;
  // Circulation inside radius rr: the line integral of the sampled velocity on the circle.
  const int m = 256;
  for (double f : {0.5, 1.0, 2.0}) {
    const double rr = f * sigma;
    std::vector<Vec3> pts(m), u;
    for (int q = 0; q < m; ++q) {
      const double th = 2 * kPi * q / m;
      pts[q] = Vec3(rr * std::cos(th), rr * std::sin(th), o.grid.origin[2] + 2 * o.grid.h);
    }
    s.sample_velocity(pts, u, Include::WakeOnly);
    double circ = 0.0;
    for (int q = 0; q < m; ++q) {
      const double th = 2 * kPi * q / m;
      circ += (-std::sin(th) * u[q][0] + std::cos(th) * u[q][1]) * rr * (2 * kPi / m);
    }
    r.radii.push_back(rr);
    r.circulation_measured.push_back(circ);
    r.circulation_reference.push_back(lamb_oseen_circulation(c.gamma, sigma, rr));
    r.circulation_max_rel_error = std::max(r.circulation_max_rel_error,
                                           std::fabs(circ / r.circulation_reference.back() - 1.0));
  }
  return r;
}

OutflowResult run_outflow(const OutflowCase& c, const StepObserver& obs) {
  OutflowResult r;
  VpmOptions o = c.base;
  const double Lyz = 2.0 * (c.R + 3.0 * c.a + 0.25);
  o.grid.h = Lyz / c.n;
  const double x_lo = -2.0 * c.R - 2.0 - c.zone, x_hi = c.R + 3.0 * c.a + 0.25;
  o.grid.n = {static_cast<int>(std::ceil((x_hi - x_lo) / o.grid.h)) + 1, c.n, c.n};
  o.grid.origin = Vec3(x_lo, -0.5 * Lyz, -0.5 * Lyz);
  o.u_inf = Vec3(-c.U, 0, 0);
  o.outflow.enabled = true;
  o.outflow.length = c.zone;
  o.outflow.rate = c.rate;
  VpmSolver s(o);
  RingSpec rs;
  rs.R = c.R;
  rs.a = c.a;
  rs.gamma = c.gamma;
  rs.axis = -Vec3::UnitX();  // travels downstream, with the free stream
  s.add_vorticity_field(gaussian_ring(o.grid, rs));
  const Diagnostics d0 = s.diagnostics();
  const double I0 = d0.linear_impulse.norm();
  if (obs) obs(s, d0);
  const long nsteps = std::lround(c.t_end / c.dt);
  const double E0 = d0.kinetic_energy;
  double imin = I0, emin = E0;
  bool exited = false;
  for (long i = 0; i < nsteps; ++i) {
    const Diagnostics& d = s.step(c.dt);
    const double I = d.linear_impulse.norm(), E = d.kinetic_energy;
    if (exited) {
      r.impulse_rise_after_exit = std::max(r.impulse_rise_after_exit, (I - imin) / I0);
      r.energy_rise_after_exit = std::max(r.energy_rise_after_exit, (E - emin) / E0);
    }
    imin = std::min(imin, I);
    emin = std::min(emin, E);
    if (I < 0.01 * I0) exited = true;
    if (obs) obs(s, d);
  }
  r.steps = nsteps;
  const Diagnostics& d1 = s.diagnostics();
  r.impulse_remaining = d1.linear_impulse.norm() / I0;
  r.energy_remaining = d1.kinetic_energy / d0.kinetic_energy;
  const VectorField& w = s.vorticity();
  const Grid& g = o.grid;
  double up = 0.0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        if (g.origin[0] + g.h * i < g.origin[0] + c.zone) continue;
        const std::size_t id = g.index(i, j, k);
        up = std::max(up, std::sqrt(w.c[0][id] * w.c[0][id] + w.c[1][id] * w.c[1][id] +
                                    w.c[2][id] * w.c[2][id]));
      }
  r.upstream_max_vorticity = up / d0.max_vorticity;
  if (!exited) r.impulse_rise_after_exit = r.energy_rise_after_exit = 1e300;  // never left
  return r;
}

ReprojectionResult run_reprojection(int n, ReprojectionMethod method) {
  VpmOptions o;
  o.grid.n = {n, n, n};
  o.grid.h = 3.2 / n;
  o.grid.origin = Vec3(-1.6, -1.6, -1.6);
  o.drop_threshold = 0.0;  // keep every node: the case is about the projection itself
  o.reprojection = method;
  RingSpec rs;
  rs.R = 1.0;
  rs.a = 0.25;
  const VectorField ring = gaussian_ring(o.grid, rs);
  // Pollution grad f, f = A exp(-|x - x0|^2 / b^2): curl-free, strongly divergent.
  VectorField polluted = ring;
  const Vec3 x0(0.3, -0.2, 0.1);
  const double b = 0.3, A = 0.25 * 5.09 * b;
  const Grid& g = o.grid;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 d = g.node(i, j, k) - x0;
        const Vec3 gf = -2.0 * A / (b * b) * std::exp(-d.squaredNorm() / (b * b)) * d;
        for (int q = 0; q < 3; ++q) polluted.c[q][g.index(i, j, k)] += gf[q];
      }
  auto max_diff = [](const VectorField& x, const VectorField& y) {
    double m = 0;
    for (int q = 0; q < 3; ++q)
      for (std::size_t i = 0; i < x.c[q].size(); ++i)
        m = std::max(m, std::fabs(x.c[q][i] - y.c[q][i]));
    return m;
  };
  VpmSolver s(o);
  s.add_vorticity_field(polluted);
  ReprojectionResult r;
  const double wring = lamb_oseen_omega(rs.gamma, rs.a, 0.0);  // Gamma/(pi a^2): ring peak
  {
    const Diagnostics& d = s.diagnostics();
    r.div_before = d.max_div_vorticity / (d.max_vorticity / g.h);
  }
  r.pollution = max_diff(s.vorticity(), ring) / wring;
  s.reproject_now();
  {
    const Diagnostics& d = s.diagnostics();
    r.div_after = d.max_div_vorticity / (d.max_vorticity / g.h);
  }
  r.residual = max_diff(s.vorticity(), ring) / wring;
  return r;
}

HighReResult run_high_re_ring(const HighReCase& c, const StepObserver& obs) {
  HighReResult r;
  r.gamma = c.re * c.nu;
  VpmOptions o = c.base;
  const double margin = 3.0 * c.a + 0.15 * c.R;
  const double L = 2.0 * (c.R + margin);
  o.grid.h = L / c.n;
  o.grid.n = {c.n, c.n, static_cast<int>(std::ceil(2 * margin / o.grid.h)) + 3};
  o.grid.origin = Vec3(-0.5 * L, -0.5 * L, -margin - o.grid.h);
  o.nu = c.nu;
  const double U = saffman_gaussian_speed(r.gamma, c.R, c.a);
  o.u_inf = Vec3(0, 0, -U);  // frame moving with the ring
  r.h = o.grid.h;
  VpmSolver s(o);
  RingSpec rs;
  rs.R = c.R;
  rs.a = c.a;
  rs.gamma = r.gamma;
  // Perturbation of the core radius on azimuthal modes 2..7 (phases fixed): seeds the
  // short- and long-wave instabilities of the ring.
  for (int m = 2; m <= 7; ++m) {
    rs.modes.push_back(m);
    rs.amp.push_back(c.amp);
    rs.phase.push_back(1.3 * m * m);
  }
  s.add_vorticity_field(gaussian_ring(o.grid, rs));
  s.reproject_now();  // the perturbed field is not solenoidal
  const Diagnostics d0 = s.diagnostics();
  const double w0 = d0.max_vorticity;
  r.dt = c.dt > 0 ? c.dt : 0.6 / w0;  // |grad u| = omega/sqrt 2 at a Gaussian core's centre
  const double turnover = 4.0 * kPi * kPi * c.a * c.a / r.gamma;
  const long nsteps = std::lround(c.turnovers * turnover / r.dt);
  if (obs) obs(s, d0);
  double emin = d0.kinetic_energy;
  for (long i = 0; i < nsteps; ++i) {
    const Diagnostics& d = s.step(r.dt);  // throws RunError on NaN / blow-up
    r.max_energy_rise = std::max(r.max_energy_rise, d.kinetic_energy / emin - 1.0);
    emin = std::min(emin, d.kinetic_energy);
    r.max_vorticity_ratio = std::max(r.max_vorticity_ratio, d.max_vorticity / w0);
    if (!std::isfinite(d.kinetic_energy)) r.finite = false;
    if (obs) obs(s, d);
  }
  r.steps = nsteps;
  const Diagnostics& d1 = s.diagnostics();
  r.energy_change = d1.kinetic_energy / d0.kinetic_energy - 1.0;
  r.enstrophy_ratio = d1.enstrophy / d0.enstrophy;
  return r;
}

}  // namespace flapsim::vpm
