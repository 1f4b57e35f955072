// Outflow run (outflow.hpp).
#include "flapsim/validation/outflow.hpp"

#include <algorithm>
#include <cmath>

#include "flapsim/validation/vortex_flows.hpp"

namespace flapsim::validation {

using namespace flapsim::vpm;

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
  const long nsteps = c.steps();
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
  r.passed = r.impulse_remaining < c.impulse_remaining_max &&
             r.impulse_rise_after_exit < c.impulse_rise_max &&
             r.energy_rise_after_exit < c.energy_rise_max &&
             r.upstream_max_vorticity < c.upstream_vorticity_max;
  return r;
}

}  // namespace flapsim::validation
