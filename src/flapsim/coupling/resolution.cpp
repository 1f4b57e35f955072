#include "flapsim/coupling/resolution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/memory.hpp"

namespace flapsim::coupling {

long steps_per_period(double T, double U0, const Resolution& r) {
  return std::lround(std::ceil(T * U0 / (r.cfl * r.h) - 1e-9));
}

Domain holding_boxes(const Domain& d, const std::vector<wake::Box>& boxes, double h) {
  Domain out = d;
  double* half[2] = {&out.half_width, &out.half_height};
  for (const wake::Box& b : boxes)
    for (int a = 1; a < 3; ++a) {
      // The grid starts at -half: the box's outward-snapped low face needs a node below it,
      // i.e. half >= reach + h (the high side then has its spare node too). When it must grow,
      // half becomes a whole number of cells (a node stays on the symmetry plane).
      const double reach = std::max(std::abs(b.lo[a]), std::abs(b.hi[a]));
      if (*half[a - 1] < reach + h - 1e-9 * h) *half[a - 1] = std::ceil((reach + h) / h - 1e-9) * h;
    }
  return out;
}

CouplingOptions apply(const CouplingOptions& model, const Resolution& r, const Domain& d) {
  if (!(r.h > 0 && r.cfl > 0 && r.core_over_h > 0 && r.mb_dt_max > 0 && r.line_points >= 3))
    throw InputError("resolution", "h, cfl, core_over_h, mb_dt_max must be > 0, line_points >= 3");
  if (!(d.front > 0 && d.half_width > 0 && d.half_height > 0 && d.bird_behind >= 0 &&
        d.wake_periods > 0 && d.outflow_length > 0))
    throw InputError("domain", "every extent of the domain must be positive");
  CouplingOptions o = model;
  const double T = 1.0 / o.gait.f, h = r.h;
  const long spp = steps_per_period(T, o.U0, r);
  o.dt = T / spp;
  o.mb_substeps = static_cast<int>(std::ceil(o.dt / r.mb_dt_max - 1e-9));
  o.line_points = r.line_points;
  // Grid: the body at the origin; the bird, wake_periods of wake and the outflow zone behind.
  const double back = d.wake_periods * o.U0 * T + d.outflow_length + d.bird_behind;
  o.vpm.grid.h = h;
  o.vpm.grid.origin = Vec3(-back, -d.half_width, -d.half_height);
  const double n[3] = {std::ceil((back + d.front) / h) + 1, std::ceil(2 * d.half_width / h) + 1,
                       std::ceil(2 * d.half_height / h) + 1};
  if (n[0] * n[1] * n[2] > 4e9)  // before the int casts below
  {
    char buf[160];
    std::snprintf(buf, sizeof buf, "h = %g m makes a grid of %.3g nodes (4e9 at most)", h,
                  n[0] * n[1] * n[2]);
    throw InputError("resolution.h",
                     std::string(buf) + ": raise resolution.h or shrink the domain");
  }
  o.vpm.grid.n = {static_cast<int>(n[0]), static_cast<int>(n[1]), static_cast<int>(n[2])};
  o.vpm.eps_over_h = r.core_over_h;  // CoupledBird gives the lines the grid's h and core
  o.vpm.outflow.enabled = true;
  o.vpm.outflow.length = d.outflow_length;
  // The zone damps the wake over the time the free stream takes to cross a quarter of it.
  o.vpm.outflow.rate = 4 * o.U0 / d.outflow_length;
  vpm::check_memory(o.vpm, "resolution.h",
                    "raise resolution.h, or shrink the domain (domain.front, domain.half_width, "
                    "domain.half_height, wake.periods)");
  return o;
}

}  // namespace flapsim::coupling
