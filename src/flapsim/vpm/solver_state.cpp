// VpmSolver::save_state / restore_state (solver.hpp, VpmState): the checkpoint of the flow.
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/solver_impl.hpp"

namespace flapsim::vpm {

VpmState VpmSolver::save_state() const {
  const Impl& m = *impl_;
  VpmState s;
  s.grid = m.opt.grid;
  s.particles = m.p;
  s.wake_valid = m.wake_valid;
  if (m.wake_valid) s.omega_wake = m.omega_w;
  s.n_on_nodes = m.n_on_nodes;
  s.omega_is_prefix = m.omega_is_prefix;
  s.node_of.assign(m.node_of.begin(), m.node_of.begin() + std::min(m.n_on_nodes, m.node_of.size()));
  s.has_bound = m.has_bound;
  if (m.has_bound) s.omega_bound = m.omega_b;
  s.t = m.t;
  s.step = m.nstep;
  s.cfl_violations = m.cfl_violations;
  s.diag_valid = m.diag_valid;
  s.diag = m.diag;
  s.total_dropped = m.tot_dropped;
  s.total_outflow = m.tot_outflow;
  s.total_lost = m.tot_lost;
  s.times = m.times;
  return s;
}

void VpmSolver::restore_state(const VpmState& s) {
  Impl& m = *impl_;
  const Grid& g = m.opt.grid;
  auto bad = [](const std::string& what) { throw InputError("checkpoint", "flow state: " + what); };
  if (s.grid.n != g.n || s.grid.h != g.h) bad("grid size or spacing differs from the run's");
  const std::size_t N = g.size(), np = s.particles.size();
  for (int a = 0; a < 3; ++a)
    if (s.particles.x[a].size() != np || s.particles.alpha[a].size() != np)
      bad("particle arrays of different lengths");
  auto field_ok = [N](const VectorField& f) {
    return f.c[0].size() == N && f.c[1].size() == N && f.c[2].size() == N;
  };
  if (s.wake_valid && !field_ok(s.omega_wake)) bad("nodal vorticity of the wrong size");
  if (s.has_bound && !field_ok(s.omega_bound)) bad("bound vorticity of the wrong size");
  if (s.n_on_nodes > np || s.node_of.size() != s.n_on_nodes) bad("particles on nodes");
  for (std::size_t id : s.node_of)
    if (id >= N) bad("particle node out of the grid");
  if (s.grid.origin != g.origin) {  // re-centred (shift_grid): the interpolator and stencils move too
    m.opt.grid = s.grid;
    m.interp = Interpolator(s.grid, m.periodic, m.opt.kernel);
    m.st = Stencils(s.grid, m.periodic);
  }
  m.p = s.particles;
  m.n_on_nodes = s.n_on_nodes;
  m.node_of.assign(s.node_of.begin(), s.node_of.end());
  m.omega_is_prefix = s.omega_is_prefix && s.wake_valid;
  m.wake_valid = s.wake_valid;
  if (s.wake_valid) {
    m.omega_w = s.omega_wake;
    if (m.u_w.c[0].size() != N) m.u_w = make_vector_field(m.opt.grid);
    m.poisson.velocity(m.omega_w, m.u_w);
  }
  m.has_bound = s.has_bound;
  m.bound_valid = false;
  if (s.has_bound) m.omega_b = s.omega_bound;
  m.t = s.t;
  m.nstep = s.step;
  m.cfl_violations = s.cfl_violations;
  m.diag = s.diag;
  m.diag_valid = s.diag_valid && s.wake_valid;
  m.tot_dropped = s.total_dropped;
  m.tot_outflow = s.total_outflow;
  m.tot_lost = s.total_lost;
  m.times = s.times;  // last: the solve above repeats one the saved times already hold
}

}  // namespace flapsim::vpm
