// Vortex-ring validation runs (vortex_ring.hpp).
#include "flapsim/validation/vortex_ring.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/core/error.hpp"
#include "flapsim/validation/vortex_flows.hpp"

namespace flapsim::validation {

using namespace flapsim::vpm;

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

long RingCase::steps() const {
  return std::lround(travel * R / saffman_gaussian_speed(gamma, R, a) / dt);
}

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
  const long nsteps = c.steps();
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
  r.passed = std::fabs(r.rel_error) < c.speed_tolerance &&
             r.circulation_rel_change < c.conservation_tolerance &&
             r.impulse_rel_change < c.conservation_tolerance;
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
  r.passed = r.finite && r.max_energy_rise < c.energy_rise_tolerance && r.energy_change <= 0.0;
  return r;
}

}  // namespace flapsim::validation
