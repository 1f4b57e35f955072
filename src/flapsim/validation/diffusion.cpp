// Lamb-Oseen diffusion run (diffusion.hpp).
#include "flapsim/validation/diffusion.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/validation/vortex_flows.hpp"

namespace flapsim::validation {

using namespace flapsim::vpm;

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
  const long nsteps = c.steps();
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
  r.passed = std::fabs(r.peak_rel_error) < c.tolerance && r.circulation_max_rel_error < c.tolerance;
  return r;
}

}  // namespace flapsim::validation
