// VpmTimes: where the wall time of the vortex particle-mesh solver (solver.hpp) goes, part by
// part of its step, for profiles (summary.json of the coupled runs, bench/vpm_bench). Read with
// VpmSolver::times().
#pragma once

namespace flapsim::vpm {

/// Where the solver's wall time goes: cumulative seconds and call counts of each part since
/// construction (std::chrono::steady_clock; reading the clock changes no result). The parts do
/// not overlap; `step` is the whole of VpmSolver::step (the sum of its parts plus the little
/// between them). P2M and the wake solve also run outside a step (sources, first sample).
struct VpmTimes {
  struct Part {
    double s = 0.0;  ///< wall seconds
    long calls = 0;
  };
  Part p2m;          ///< particles -> mesh (stages, end of step, sources, ensure_wake)
  Part stage_solve;  ///< Poisson velocity solves of the RK stages (wake + bound vorticity)
  Part m2p;          ///< mesh -> particles at the RK stages (velocity and rhs)
  Part stretching;   ///< stretching + diffusion sweeps (stencil.hpp)
  Part rk_update;    ///< the particle updates of the RK stages
  Part outflow;      ///< outflow damping of the particles and its closure on the nodes
  Part edges;        ///< periodic wrap, removal of particles leaving an unbounded edge
  Part remesh;       ///< particles from the nodal vorticity
  Part filter;       ///< regularisation filter
  Part reproject;    ///< reprojection of the vorticity (its Poisson solves included)
  Part wake_solve;   ///< velocity of the new wake (end of step, or after a source change)
  Part bound_solve;  ///< velocity of the bound vorticity
  Part diagnostics;  ///< field integrals, max |div omega|
  Part sampling;     ///< sample_velocity(_gradient): M2P at the points
  Part sources;      ///< add_particles, set_bound_vorticity (the deposits)
  Part step;         ///< VpmSolver::step as a whole

  /// Calls f(name, part) for every part, in the order of the list above.
  template <class F>
  void for_each(F&& f) const {
    f("p2m", p2m), f("stage_solve", stage_solve), f("m2p", m2p), f("stretching", stretching);
    f("rk_update", rk_update), f("outflow", outflow), f("edges", edges), f("remesh", remesh);
    f("filter", filter), f("reproject", reproject), f("wake_solve", wake_solve);
    f("bound_solve", bound_solve), f("diagnostics", diagnostics), f("sampling", sampling);
    f("sources", sources), f("step", step);
  }
};

}  // namespace flapsim::vpm
