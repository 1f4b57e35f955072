// VpmSolver (solver.hpp): construction and option checks, the cached wake and bound velocity,
// the diagnostics and the accessors. The stages of the step live in solver_step.cpp and the
// files it names (solver_impl.hpp lists them all).
#include "flapsim/vpm/solver.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/vpm/memory.hpp"
#include "flapsim/vpm/solver_impl.hpp"

namespace flapsim::vpm {

namespace {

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
  check_memory(o, "vpm options", "use a coarser grid spacing h or a smaller grid");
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

VpmSolver::Impl::Impl(const VpmOptions& o)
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

void VpmSolver::Impl::check_inside(const Vec3& x, const char* what) const {
  const std::array<double, 3> xa{x[0], x[1], x[2]};
  if (!interp.inside(xa)) {
    std::ostringstream os;
    os << what << ": point (" << x[0] << ", " << x[1] << ", " << x[2]
       << ") m lies outside the grid's interpolation region";
    throw std::invalid_argument(os.str());
  }
}

void VpmSolver::Impl::ensure_wake() {
  if (wake_valid) return;
  {
    ScopedTime st_(times.p2m);
    interp.p2m(p, omega_w);
    omega_is_prefix = false;
  }
  ScopedTime st_(times.wake_solve);
  poisson.velocity(omega_w, u_w);
  wake_valid = true;
}

void VpmSolver::Impl::ensure_bound() {
  if (!has_bound || bound_valid) return;
  ScopedTime st_(times.bound_solve);
  if (u_b.c[0].size() != opt.grid.size()) u_b = make_vector_field(opt.grid);
  poisson.velocity(omega_b, u_b);
  bound_valid = true;
}

void VpmSolver::Impl::invalidate() {
  wake_valid = false;
  diag_valid = false;
}

void VpmSolver::Impl::fill_diagnostics(Diagnostics& d) {
  ensure_wake();
  ScopedTime st_(times.diagnostics);
  field_diagnostics(opt.grid, st, omega_w, u_w, fully_unbounded, d);
  d.step = nstep;
  d.t = t;
  d.particles = p.size();
  d.cfl_violations = cfl_violations;
  if (!std::isfinite(d.max_vorticity) || !std::isfinite(d.kinetic_energy) ||
      !std::isfinite(d.enstrophy))
    throw RunError(nstep, "vorticity", "non-finite vorticity or energy on the grid");
}

VpmSolver::VpmSolver(const VpmOptions& options) : impl_(std::make_unique<Impl>(options)) {}
VpmSolver::~VpmSolver() = default;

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
const VpmTimes& VpmSolver::times() const { return impl_->times; }
const Particles& VpmSolver::particles() const { return impl_->p; }

Vec3 VpmSolver::shift_grid(const std::array<int, 3>& cells) { return impl_->shift_grid(cells); }

void VpmSolver::set_particles(const Particles& p) {
  impl_->p = p;
  impl_->n_on_nodes = 0;
  impl_->omega_is_prefix = false;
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

Vec3 VpmSolver::total_dropped() const { return impl_->tot_dropped; }
Vec3 VpmSolver::total_outflow_removed() const { return impl_->tot_outflow; }
Vec3 VpmSolver::total_boundary_lost() const { return impl_->tot_lost; }
PoissonSolver& VpmSolver::poisson_solver() { return impl_->poisson; }

}  // namespace flapsim::vpm
