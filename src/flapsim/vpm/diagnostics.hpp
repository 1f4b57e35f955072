// Flow diagnostics of the vortex particle-mesh solver (one record per step).
//
// Integrals are sums over the grid nodes times h^3 of the nodal vorticity omega (1/s) and the
// wake velocity u (m/s, without the free stream), positions x in frame D (m):
//   total vorticity   Omega = int omega dV                      (m^3/s)
//   linear impulse    I = 1/2 int x cross omega dV              (m^4/s)
//   angular impulse   A = 1/3 int x cross (x cross omega) dV    (m^5/s)
//   enstrophy         Z = int |omega|^2 dV                      (m^3/s^2)
//   kinetic energy    E (per unit density, m^5/s^2): in a fully unbounded domain
//                     E = int u . (x cross omega) dV (Saffman, Vortex Dynamics 1992, ch. 3),
//                     exact for compact vorticity and blind to the grid truncating u's tail;
//                     with a periodic axis E = 1/2 int |u|^2 dV over the grid (per period).
//   max |omega|, max |div omega| (D1 differences, stencil.hpp), particle count.
// Reductions go slab by slab and then serially: results do not depend on the thread count.
#pragma once

#include <cstddef>

#include "flapsim/core/types.hpp"
#include "flapsim/vpm/grid.hpp"
#include "flapsim/vpm/stencil.hpp"

namespace flapsim::vpm {

struct Diagnostics {
  long step = 0;   ///< completed steps
  double t = 0.0;  ///< s
  Vec3 total_vorticity = Vec3::Zero();
  Vec3 linear_impulse = Vec3::Zero();
  Vec3 angular_impulse = Vec3::Zero();
  double enstrophy = 0.0;
  double kinetic_energy = 0.0;
  double max_vorticity = 0.0;      ///< 1/s
  double max_div_vorticity = 0.0;  ///< 1/(m s)
  std::size_t particles = 0;
  // About the last step:
  double lcfl = 0.0;                      ///< dt * max |grad u| (Frobenius) over its RK stages
  double max_grad_u = 0.0;                ///< 1/s
  Vec3 dropped_vorticity = Vec3::Zero();  ///< int omega of particles dropped by remeshing (m^3/s)
  double dropped_abs = 0.0;               ///< sum |alpha| of dropped particles (m^3/s)
  Vec3 outflow_removed = Vec3::Zero();    ///< int omega removed by the outflow zone (m^3/s)
  Vec3 boundary_lost = Vec3::Zero();      ///< int omega of particles that left the grid (m^3/s)
  bool remeshed = false, filtered = false, reprojected = false;
  long cfl_violations = 0;  ///< steps so far with lcfl above the limit (cumulative)
};

/// Fills the field integrals of d (everything above `particles`) from omega and u.
/// fully_unbounded selects the energy formula.
void field_diagnostics(const Grid& grid, const Stencils& st, const VectorField& omega,
                       const VectorField& u, bool fully_unbounded, Diagnostics& d);

}  // namespace flapsim::vpm
