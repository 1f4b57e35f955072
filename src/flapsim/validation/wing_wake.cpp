// The prescribed and VPM wakes of a lone lifting line (wing_wake.hpp).
#include "flapsim/validation/wing_wake.hpp"

#include <cmath>

#include "flapsim/liftingline/prescribed_wake.hpp"
#include "flapsim/vpm/interp.hpp"
#include "flapsim/vpm/solver.hpp"

namespace flapsim::validation {
namespace {

namespace ll = flapsim::liftingline;

class PrescribedWingWake final : public WingWake {
 public:
  PrescribedWingWake(const Vec3& u, double sigma) : w_(u, sigma) {}
  std::vector<Vec3> sample(const std::vector<Vec3>& x) override {
    std::vector<Vec3> u(x.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(x.size()); ++k)
      u[k] = w_.velocity(x[k]);
    return u;
  }
  void add(const std::vector<ll::VortexParticle>& shed,
           const std::vector<ll::VortexParticle>&) override {
    w_.add(shed);
  }
  void step(double dt) override { w_.advance(dt); }
  Vec3 total_vorticity() override { return w_.total_vorticity(); }
  std::size_t particles() override { return w_.particles().size(); }

 private:
  ll::PrescribedWake w_;
};

class VpmWingWake final : public WingWake {
 public:
  /// closed_interval > 0: every that many steps the wake is reprojected together with the
  /// bound vorticity that closes it (step()); o.reproject must then be false.
  /// shed_on_nodes: the shed particles are spread onto the nodes (M4' P2M) and enter the flow as
  /// one particle per node. The solver gives every added particle the volume h^3, and its
  /// stretching increment is V_p (omega_grid . grad) u: a sheet shed as several elements per
  /// cell (the more, the more the points move) would be stretched several times over in its
  /// first step. On the nodes each cell's vorticity is one particle of volume h^3.
  VpmWingWake(const vpm::VpmOptions& o, int closed_interval, bool shed_on_nodes)
      : s_(o),
        interp_(o.grid, {false, false, false}, o.kernel),
        every_(closed_interval),
        on_nodes_(shed_on_nodes) {}
  std::vector<Vec3> sample(const std::vector<Vec3>& x) override {
    std::vector<Vec3> u;
    s_.sample_velocity(x, u, vpm::Include::WakeOnly);
    return u;
  }
  void add(const std::vector<ll::VortexParticle>& shed,
           const std::vector<ll::VortexParticle>& bound) override {
    std::vector<Vec3> x, a;
    if (on_nodes_) {  // see shed_on_nodes
      vpm::Particles q;
      const double h3 = std::pow(s_.grid().h, 3);
      for (const auto& p : shed)
        q.push({p.x[0], p.x[1], p.x[2]}, {p.alpha[0], p.alpha[1], p.alpha[2]}, h3);
      vpm::VectorField w;
      interp_.p2m(q, w);
      if (!shed.empty()) s_.add_vorticity_field(w);
    } else {
      for (const auto& p : shed) x.push_back(p.x), a.push_back(p.alpha);
      if (!x.empty()) s_.add_particles(x, a, 0.0);
    }
    x.clear();
    a.clear();
    for (const auto& p : bound) x.push_back(p.x), a.push_back(p.alpha);
    s_.set_bound_vorticity(x, a, 0.0);
    bound_x_ = x;
    bound_a_ = a;
  }
  /// Closed reprojection: the particles alone are an open field (the shed trailing vortices end
  /// where the bound line closes them), so the solver's own reprojection (particles only)
  /// would project the open ends away. Instead, after the step: omega_w <- P(omega_w + omega_b)
  /// - omega_b on the nodes, with omega_b the bound line where the fluid carried the shed
  /// sheet's open edge (bound positions + dt (u_inf + wake velocity)), spread by the same M4'
  /// P2M (the gradient method: one Poisson solve and three P2M every `every_` steps).
  void step(double dt) override {
    std::vector<Vec3> u;
    const bool now = every_ > 0 && (steps_ + 1) % every_ == 0 && !bound_x_.empty();
    if (now) s_.sample_velocity(bound_x_, u, vpm::Include::WakeOnly);  // reused by the step
    s_.step(dt);
    ++steps_;
    if (!now) return;
    vpm::Particles q;
    const double h3 = std::pow(s_.grid().h, 3);
    for (std::size_t i = 0; i < bound_x_.size(); ++i) {
      const Vec3 x = bound_x_[i] + dt * u[i];
      q.push({x[0], x[1], x[2]}, {bound_a_[i][0], bound_a_[i][1], bound_a_[i][2]}, h3);
    }
    vpm::VectorField wb;
    interp_.p2m(q, wb);
    s_.add_vorticity_field(wb);
    s_.reproject_now();
    for (auto& c : wb.c)
      for (double& v : c) v = -v;
    s_.add_vorticity_field(wb);
  }
  /// Particles + everything the solver removed (dropped by remeshing, damped in the outflow
  /// zone, lost at the unbounded edges): what the line shed minus what the flow changed.
  Vec3 total_vorticity() override {
    Vec3 t = Vec3::Zero();
    const auto& p = s_.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      t += Vec3(p.alpha[0][i], p.alpha[1][i], p.alpha[2][i]);
    return t + s_.total_dropped() + s_.total_outflow_removed() + s_.total_boundary_lost();
  }
  std::size_t particles() override { return s_.particles().size(); }
  bool has_integrals() const override { return true; }
  Vec3 impulse() override { return s_.diagnostics().linear_impulse; }
  std::vector<double> vorticity_field() override {
    const vpm::VectorField& w = s_.vorticity();
    std::vector<double> f;
    f.reserve(3 * w.c[0].size());
    for (const auto& c : w.c) f.insert(f.end(), c.begin(), c.end());
    return f;
  }

 private:
  vpm::VpmSolver s_;
  vpm::Interpolator interp_;
  int every_ = 0;
  bool on_nodes_ = false;
  long steps_ = 0;
  std::vector<Vec3> bound_x_, bound_a_;
};

}  // namespace

std::unique_ptr<WingWake> make_wing_wake(const WingWakeSpec& spec, double b, double U, double h,
                                         double core_over_h) {
  if (spec.model == WakeModel::Prescribed)
    return std::make_unique<PrescribedWingWake>(Vec3(-U, 0, 0), core_over_h * h);
  vpm::VpmOptions o;
  o.grid.h = h;
  o.grid.origin = Vec3(-spec.vpm_length_spans * b, -0.75 * b, -0.5 * b);
  o.grid.n = {static_cast<int>(std::ceil((spec.vpm_length_spans + 0.5) * b / h)),
              static_cast<int>(std::ceil(1.5 * b / h)) + 1, static_cast<int>(std::ceil(b / h)) + 1};
  o.u_inf = Vec3(-U, 0, 0);
  o.eps_over_h = core_over_h;
  o.outflow.enabled = true;
  o.outflow.length = 0.5 * b;
  o.outflow.rate = 4 * U / b;
  o.reproject = spec.vpm_reprojection == VpmReprojection::Particles;
  o.reproject_interval = spec.vpm_reproject_interval;
  // The closed projection uses the gradient method: the curl method's grid-scale filtering
  // (reproject.hpp) would smooth the sharp bound line, and subtracting the unsmoothed line
  // afterwards leaves a grid-scale defect at the line (C_L dips 2 % for a step at b/32).
  const bool closed = spec.vpm_reprojection == VpmReprojection::Closed;
  if (closed) o.reprojection = vpm::ReprojectionMethod::Gradient;
  return std::make_unique<VpmWingWake>(o, closed ? o.reproject_interval : 0,
                                       spec.vpm_shed == VpmShed::Nodes);
}

}  // namespace flapsim::validation
