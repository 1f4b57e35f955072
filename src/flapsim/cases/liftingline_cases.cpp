// Validation cases of the immersed lifting line (issue 5): `elliptic-wing`, `ll-remap`,
// `impulsive-start`. A planar elliptic wing at a fixed incidence in a uniform stream, with the
// thin-airfoil polar, is run from an impulsive start to steady state; the wake is either
//   wake.model = "prescribed": the shed particles carried by the free stream (the flat wake
//                Prandtl's theory assumes; liftingline/prescribed_wake.hpp), or
//   wake.model = "vpm":        the VPM flow solver (vpm/solver.hpp): particles shed into it,
//                bound vorticity set each step, the line sampling the wake-only velocity.
// The wing is at rest in the domain frame D, the free stream is (-U, 0, 0); chord along -X
// tilted nose-up by the incidence; Z down, so lift is -F_z and drag -F_x.
// Resolution: h = b / n (n = resolution.n_per_span); sheet spacing h, Biot-Savart core and
// particle radius delta = core_over_h * h, U dt = cfl * h, cosine-spaced points (n/2 intervals).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/liftingline/planform.hpp"
#include "flapsim/liftingline/prescribed_wake.hpp"
#include "flapsim/liftingline/solve.hpp"
#include "flapsim/polar/thin_airfoil.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/vpm/interp.hpp"
#include "flapsim/vpm/solver.hpp"

namespace flapsim::cases {
namespace {

namespace ll = flapsim::liftingline;
using scenario::Params;
using scenario::Schema;

// ---- wakes ------------------------------------------------------------------------------------
class Wake {
 public:
  virtual ~Wake() = default;
  /// Free stream + wake (not the bound vorticity) at the points, m/s.
  virtual std::vector<Vec3> sample(const std::vector<Vec3>& x) = 0;
  virtual void add(const std::vector<ll::VortexParticle>& shed,
                   const std::vector<ll::VortexParticle>& bound) = 0;
  virtual void step(double dt) = 0;
  virtual Vec3 total_vorticity() = 0;  ///< integral of the free vorticity, m^3/s
  virtual std::size_t particles() = 0;
  /// Linear impulse 1/2 int x cross omega dV (m^4/s) of the free vorticity, if the wake
  /// computes it (the VPM: vpm/diagnostics.hpp).
  virtual bool has_integrals() const { return false; }
  virtual Vec3 impulse() { return Vec3::Zero(); }
  /// Nodal vorticity (1/s) of the wake, flattened (VPM only; empty otherwise).
  virtual std::vector<double> vorticity_field() { return {}; }
};

class Prescribed final : public Wake {
 public:
  Prescribed(const Vec3& u, double sigma) : w_(u, sigma) {}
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

class Vpm final : public Wake {
 public:
  /// closed_interval > 0: every that many steps the wake is reprojected together with the
  /// bound vorticity that closes it (below); o.reproject must then be false.
  /// shed_on_nodes: the shed particles are spread onto the nodes (M4' P2M) and enter the flow as
  /// one particle per node. The solver gives every added particle the volume h^3, and its
  /// stretching increment is V_p (omega_grid . grad) u: a sheet shed as several elements per
  /// cell (the more, the more the points move) would be stretched several times over in its
  /// first step. On the nodes each cell's vorticity is one particle of volume h^3.
  Vpm(const vpm::VpmOptions& o, int closed_interval, bool shed_on_nodes)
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

// ---- one wing run -----------------------------------------------------------------------------
struct WingConfig {
  double AR = 8, b = 1, U = 10, rho = 1.225, incidence = 5 * kDegToRad;
  int n = 48;  // h = b / n
  double core_over_h = 2, cfl = 2, spans = 5;
  std::string wake = "prescribed";
  bool remap = false;
  bool remap_wake_field = false;  // keep the final VPM vorticity field (ll-remap)
  double vpm_length = 3;          // wake length of the VPM domain, spans
  std::string vpm_reprojection = "closed";
  int vpm_reproject_interval = 20;
  std::string vpm_shed = "particles";
  std::string name;
};

struct WingOutcome {
  double cl = 0, cdi = 0, gamma_err = 0, cl_prandtl = 0, cdi_prandtl = 0, ar = 8;
  std::vector<double> t, cl_t;
  Vec3 closure = Vec3::Zero();  // |bound + free vorticity| at the end, m^3/s
  double closure_scale = 0;     // |bound vorticity|, m^3/s
  std::vector<Vec3> probe_u;    // wake-induced velocity at the probe rake (free stream removed)
  // VPM wake only: the lift from the wake's impulse (the vorticity the line handed over),
  //   C_L,I = rho (dI_z/dt) / (q S)  (force on the body = -rho dI/dt, lift = -F_z),
  // the slope fitted while the wake grows from 1 span to 0.25 b before the outflow zone.
  double cl_impulse = 0;
  bool has_integrals = false;
  Vec3 impulse = Vec3::Zero();  // final linear impulse of the wake, m^4/s
  std::vector<double> omega;    // final nodal vorticity of the wake (VPM), 1/s
  int max_iterations = 0;
  bool converged = true;
  long steps = 0, polar_extended = 0;
  std::size_t particles = 0;
  double wall = 0;
};

io::PolyData line_poly(const ll::Line& L) {
  io::PolyData p;
  io::DataArray g{"gamma_m2_s", 1, {}}, a{"alpha_deg", 1, {}}, cl{"CL", 1, {}}, c{"chord_m", 1, {}},
      f{"force_N", 3, {}};
  std::vector<std::int64_t> idx;
  for (std::size_t k = 0; k < L.geometry.size(); ++k) {
    const auto& q = L.geometry[k];
    const auto& r = L.result.points[k];
    p.points.push_back({q.x.x(), q.x.y(), q.x.z()});
    idx.push_back(static_cast<std::int64_t>(k));
    g.values.push_back(r.gamma);
    a.values.push_back(r.alpha * kRadToDeg);
    cl.values.push_back(r.cl);
    c.values.push_back(q.chord);
    f.values.insert(f.values.end(), {r.force.x(), r.force.y(), r.force.z()});
  }
  p.lines.push_back(idx);
  p.point_data = {g, a, cl, c, f};
  return p;
}

/// Stations of step i for the re-distributed line: the count varies between n0 - 4 and n0 + 4
/// and the cosine parameter is jittered by up to +-0.35 of a spacing (deterministic).
std::vector<double> remapped_stations(double b, int n0, long i) {
  const int n = std::max(4, n0 + static_cast<int>((i * 7) % 9) - 4);
  std::vector<double> y(n + 1);
  unsigned s = 2654435761u * static_cast<unsigned>(i + 1);
  for (int k = 0; k <= n; ++k) {
    s = 1664525u * s + 1013904223u;
    const double j = (k == 0 || k == n) ? 0.0 : 0.7 * (double(s >> 8) / double(1u << 24) - 0.5);
    y[k] = -0.5 * b * std::cos(kPi * (k + j) / n);
  }
  return y;
}

/// Least-squares slope of f(t) over the samples with ta <= t <= tb (0 if fewer than 3).
double fit_slope(const std::vector<double>& t, const std::vector<double>& f, double ta, double tb) {
  double n = 0, st = 0, sf = 0, stt = 0, stf = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= ta && t[i] <= tb) {
      n += 1, st += t[i], sf += f[i], stt += t[i] * t[i], stf += t[i] * f[i];
    }
  if (n < 3) return 0;
  return (n * stf - st * sf) / (n * stt - st * st);
}

WingOutcome run_wing(const WingConfig& cfg, scenario::RunContext& ctx, bool write) {
  const auto t0 = std::chrono::steady_clock::now();
  const double b = cfg.b, U = cfg.U, S = b * b / cfg.AR, c0 = 4 * b / (kPi * cfg.AR);
  const double h = b / cfg.n, dt = cfg.cfl * h / U;
  ll::LineParams p;
  p.rho = cfg.rho;
  p.spacing = h;
  p.delta = cfg.core_over_h * h;
  p.particle_volume = h * h * h;
  std::vector<ll::Line> lines(1);
  lines[0].name = cfg.name;
  lines[0].polar = std::make_shared<polar::ThinAirfoilPolar>();
  std::unique_ptr<Wake> wake;
  if (cfg.wake == "vpm") {
    vpm::VpmOptions o;
    o.grid.h = h;
    o.grid.origin = Vec3(-cfg.vpm_length * b, -0.75 * b, -0.5 * b);
    o.grid.n = {static_cast<int>(std::ceil((cfg.vpm_length + 0.5) * b / h)),
                static_cast<int>(std::ceil(1.5 * b / h)) + 1,
                static_cast<int>(std::ceil(b / h)) + 1};
    o.u_inf = Vec3(-U, 0, 0);
    o.eps_over_h = cfg.core_over_h;
    o.outflow.enabled = true;
    o.outflow.length = 0.5 * b;
    o.outflow.rate = 4 * U / b;
    // Reprojection every o.reproject_interval steps (docs/validation/liftingline.md):
    // "closed" (default) projects wake + bound line (Vpm::step); "particles" is the solver's
    // own, which projects the particle field although it is open (the trailing vortices end
    // where the bound line closes them); "off" lets div omega grow (then int omega drifts).
    o.reproject = cfg.vpm_reprojection == "particles";
    o.reproject_interval = cfg.vpm_reproject_interval;
    // The closed projection uses the gradient method: the curl method's grid-scale filtering
    // (reproject.hpp) would smooth the sharp bound line, and subtracting the unsmoothed line
    // afterwards leaves a grid-scale defect at the line (C_L dips 2 % for a step at b/32).
    if (cfg.vpm_reprojection == "closed") o.reprojection = vpm::ReprojectionMethod::Gradient;
    wake = std::make_unique<Vpm>(o, cfg.vpm_reprojection == "closed" ? o.reproject_interval : 0,
                                 cfg.vpm_shed == "nodes");
  } else {
    wake = std::make_unique<Prescribed>(Vec3(-U, 0, 0), p.delta);
    p.convection = Vec3(-U, 0, 0);  // the prescribed wake moves with the free stream
  }
  const long steps = std::lround(cfg.spans * b / (U * dt));
  const std::vector<double> y_fixed = ll::cosine_stations(b, cfg.n / 2);
  const double clp = 2 * kPi * cfg.incidence / (1 + 2 / cfg.AR);
  WingOutcome out;
  out.cl_prandtl = clp;
  out.ar = cfg.AR;
  out.cdi_prandtl = clp * clp / (kPi * cfg.AR);
  io::CsvWriter* csv = nullptr;
  if (write)
    csv = &ctx.out.timeseries(
        {"t_s", "s_chords", "CL", "CDi", "gamma_mean_m2_s", "gamma_min_m2_s", "gamma_max_m2_s",
         "Fx_N", "Fz_N", "My_Nm", "iterations", "points", "particles", "closure_y_m3_s"},
        cfg.name);
  ctx.progress.start(cfg.name, steps);
  std::vector<ll::VortexParticle> shed, bound;
  std::vector<double> t_int, iz_int;  // wake impulse after each step (VPM)
  for (long i = 0; i < steps; ++i) {
    const std::vector<double> y = cfg.remap ? remapped_stations(b, cfg.n / 2, i) : y_fixed;
    lines[0].geometry = ll::straight_wing(
        y, [&](double s) { return ll::elliptic_chord(s, b, c0); }, cfg.incidence, Vec3::Zero(),
        Vec3::Zero());
    std::vector<Vec3> x;
    for (const auto& q : lines[0].geometry) x.push_back(q.x);
    const std::vector<std::vector<Vec3>> u{wake->sample(x)};
    const ll::StepReport r = ll::solve_step(lines, u, p, dt);
    out.converged = out.converged && r.converged;
    out.max_iterations = std::max(out.max_iterations, r.iterations);
    shed.clear();
    bound.clear();
    ll::shed_particles(lines, p, shed);
    ll::bound_particles(lines, p, bound);
    wake->add(shed, bound);
    ll::end_step(lines);
    const ll::LineResult& R = lines[0].result;
    const double qS = 0.5 * cfg.rho * U * U * S;
    const double t = (i + 1) * dt;
    out.t.push_back(i * dt);
    out.cl_t.push_back(-R.force.z() / qS);
    out.polar_extended += R.polar_extended;
    // int omega_y of free + bound vorticity (0 for a closed field), m^3/s.
    double closure_y = 0;
    if (csv) {
      closure_y = wake->total_vorticity().y();
      for (const auto& q : bound) closure_y += q.alpha.y();
    }
    if (csv)
      csv->row({i * dt, 2 * U * i * dt / (b / cfg.AR), -R.force.z() / qS, -R.force.x() / qS,
                R.gamma_mean, R.gamma_min, R.gamma_max, R.force.x(), R.force.z(), R.moment.y(),
                double(r.iterations), double(lines[0].geometry.size()), double(wake->particles()),
                closure_y});
    if (i + 1 == steps) {
      // Closure: free vorticity (before it moves) + bound line.
      Vec3 ib = Vec3::Zero();
      for (const auto& q : bound) ib += q.alpha;
      out.closure = wake->total_vorticity() + ib;
      out.closure_scale = ib.norm();
      if (write) ctx.out.poly(cfg.name + "_line", i, i * dt, line_poly(lines[0]));
    }
    wake->step(dt);
    if (wake->has_integrals()) {
      t_int.push_back(t);
      iz_int.push_back(wake->impulse().z());
    }
    ctx.progress.update(i + 1, t);
  }
  ctx.progress.finish();
  const ll::LineResult& R = lines[0].result;
  const double qS = 0.5 * cfg.rho * U * U * S;
  out.cl = -R.force.z() / qS;
  out.cdi = -R.force.x() / qS;
  const double G0 = 2 * U * S * clp / (kPi * b);
  for (std::size_t k = 0; k < lines[0].geometry.size(); ++k) {
    const double e = 2 * lines[0].geometry[k].x.y() / b;
    if (std::abs(e) <= 0.9)
      out.gamma_err =
          std::max(out.gamma_err, std::abs(R.points[k].gamma - G0 * std::sqrt(1 - e * e)) / G0);
  }
  // Probe rake half a span behind the wing, 0.1 b below the sheet (5 h at n = 48: outside the
  // particle cores): the wake's induced velocity.
  std::vector<Vec3> probes;
  for (int k = 0; k <= 24; ++k)
    probes.push_back(Vec3(-0.5 * b, -0.6 * b + 1.2 * b * k / 24, 0.1 * b));
  out.probe_u = wake->sample(probes);
  for (Vec3& v : out.probe_u) v -= Vec3(-U, 0, 0);
  if (wake->has_integrals()) {
    out.has_integrals = true;
    out.impulse = wake->impulse();
    if (cfg.remap_wake_field) out.omega = wake->vorticity_field();
    // Window: wake between 1 span long and its start 0.25 b before the outflow zone.
    const double ta = b / U, tb = (cfg.vpm_length - 0.5 - 0.25) * b / U;
    const double si = fit_slope(t_int, iz_int, ta, tb);
    const double qS = 0.5 * cfg.rho * U * U * S;
    out.cl_impulse = cfg.rho * si / qS;
  }
  out.steps = steps;
  out.particles = wake->particles();
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// ---- keys -------------------------------------------------------------------------------------
/// Keys of every wing case; the defaults (n, wake model, run length) differ per case.
void wing_keys(Schema& s, double ar, std::int64_t n, const std::string& wake = "prescribed",
               double spans = 5.0, double vpm_length = 3.0) {
  s.real("wing.aspect_ratio", ar, {1, 50}, "", "aspect ratio b^2/S of the elliptic wing");
  s.real("wing.span", 1.0, Schema::positive(), "m", "span b");
  s.real("wing.incidence", 5.0, {-15, 15}, "deg", "geometric incidence (thin-airfoil polar)");
  s.real("flow.speed", 10.0, Schema::positive(), "m/s", "free-stream speed U");
  s.real("flow.density", 1.225, Schema::positive(), "kg/m3", "air density");
  s.integer("resolution.n_per_span", n, {8, 1024}, "h = b / n; the line has n/2 cosine intervals");
  s.real("resolution.core_over_h", 2.0, {0.5, 8}, "", "Biot-Savart core / particle radius in h");
  s.real("resolution.cfl", 2.0, {0.25, 8}, "", "U dt / h");
  s.real("run.spans", spans, {0.1, 100}, "", "run length: wake length in spans");
  s.string("wake.model", wake, {"prescribed", "vpm"},
           "prescribed: free-stream-convected particles; vpm: the VPM flow solver");
  s.real("wake.vpm_length", vpm_length, {0.5, 50}, "",
         "VPM domain length behind the wing, spans (the last 0.5 b is the outflow zone)");
  s.string("wake.vpm_reprojection", std::string("closed"), {"closed", "particles", "off"},
           "VPM, every vpm_reproject_interval steps: closed = project wake + bound line (gradient "
           "method), "
           "particles = the solver's own (of the open particle field), off = none");
  s.integer("wake.vpm_reproject_interval", 20, {1, 1000},
            "VPM: steps between reprojections (paper: 20)");
  s.string("wake.vpm_shed", std::string("particles"), {"particles", "nodes"},
           "VPM: shed particles enter as they are (each given volume h^3 by the solver) or as "
           "nodal vorticity (one particle of volume h^3 per node)");
}

WingConfig wing_config(const Params& prm) {
  WingConfig c;
  c.AR = prm.real("wing.aspect_ratio");
  c.b = prm.real("wing.span");
  c.incidence = prm.real("wing.incidence") * kDegToRad;
  c.U = prm.real("flow.speed");
  c.rho = prm.real("flow.density");
  c.n = static_cast<int>(prm.integer("resolution.n_per_span"));
  c.core_over_h = prm.real("resolution.core_over_h");
  c.cfl = prm.real("resolution.cfl");
  c.spans = prm.real("run.spans");
  c.wake = prm.string("wake.model");
  c.vpm_length = prm.real("wake.vpm_length");
  c.vpm_reprojection = prm.string("wake.vpm_reprojection");
  c.vpm_reproject_interval = static_cast<int>(prm.integer("wake.vpm_reproject_interval"));
  c.vpm_shed = prm.string("wake.vpm_shed");
  return c;
}

nlohmann::json outcome_json(const WingOutcome& o) {
  nlohmann::json j = {{"CL", o.cl},
                      {"CL_over_prandtl", o.cl / o.cl_prandtl},
                      {"CDi", o.cdi},
                      {"CDi_over_prandtl", o.cdi / o.cdi_prandtl},
                      {"gamma_max_error_over_root", o.gamma_err},
                      {"closure_int_omega", o.closure.norm()},
                      {"closure_int_omega_xyz", {o.closure.x(), o.closure.y(), o.closure.z()}},
                      {"bound_int_omega", o.closure_scale},
                      {"max_newton_iterations", o.max_iterations},
                      {"all_converged", o.converged},
                      {"polar_extended", o.polar_extended},
                      {"steps", o.steps},
                      {"particles", o.particles},
                      {"wall_s", o.wall},
                      {"CDi_over_CL2_piAR", o.cdi / (o.cl * o.cl / (kPi * o.ar))}};
  if (o.has_integrals) {
    j["CL_wake_impulse"] = o.cl_impulse;
    j["CL_line_over_wake_impulse"] = o.cl / o.cl_impulse;
  }
  return j;
}

// ---- elliptic-wing ----------------------------------------------------------------------------
void run_elliptic(const Params& prm, scenario::RunContext& ctx) {
  WingConfig base = wing_config(prm);
  // --quick: the first aspect ratio only (both resolutions: the tolerances apply to the finer).
  std::vector<double> ars{base.AR, prm.real("wing.second_aspect_ratio")};
  if (ctx.quick) ars.resize(1);
  const int n_coarse = static_cast<int>(prm.integer("resolution.coarse_n_per_span"));
  const std::vector<int> ns{n_coarse > 0 ? n_coarse : base.n / 2, base.n};
  FLAPSIM_CHECK(ns[0] < ns[1], "resolution.coarse_n_per_span must be below n_per_span");
  const double tol_cl = prm.real("tolerance.cl"), tol_cdi = prm.real("tolerance.cdi"),
               tol_g = prm.real("tolerance.gamma");
  bool ok = true;
  auto& M = ctx.result.metrics;
  for (double ar : ars) {
    double prev_cl_err = -1, prev_cdi_err = -1;
    for (int n : ns) {
      WingConfig c = base;
      c.AR = ar;
      c.n = n;
      c.name = "AR" + std::to_string(static_cast<int>(std::lround(ar))) + "_n" + std::to_string(n);
      const WingOutcome o = run_wing(c, ctx, true);
      M[c.name] = outcome_json(o);
      const double e_cl = std::abs(o.cl / o.cl_prandtl - 1),
                   e_cdi = std::abs(o.cdi / o.cdi_prandtl - 1);
      ok = ok && o.converged;
      // Closure is exact with the prescribed wake; with the VPM the flow solver's own
      // discretisation (stretching, reprojection, edges) changes int omega: reported only.
      if (c.wake == "prescribed") ok = ok && o.closure.norm() <= 1e-10 * o.closure_scale + 1e-14;
      if (n == ns.back()) {  // the tolerances apply to the finest resolution
        ok = ok && e_cl <= tol_cl && e_cdi <= tol_cdi && o.gamma_err <= tol_g;
        ctx.result.headline[c.name] = {{"CL/CL_prandtl", o.cl / o.cl_prandtl},
                                       {"CDi/CDi_prandtl", o.cdi / o.cdi_prandtl}};
      }
      if (prev_cl_err >= 0) {  // refining must reduce both errors (convergence)
        M[c.name]["converging"] = e_cl < prev_cl_err && e_cdi < prev_cdi_err;
        ok = ok && e_cl < prev_cl_err && e_cdi < prev_cdi_err;
      }
      prev_cl_err = e_cl;
      prev_cdi_err = e_cdi;
    }
  }
  ctx.result.reference = {
      {"CL", "Prandtl 2 pi alpha / (1 + 2/AR), within tolerance.cl at the finest resolution"},
      {"CDi", "CL^2 / (pi AR), within tolerance.cdi"},
      {"gamma", "elliptic Gamma0 sqrt(1 - (2y/b)^2), Gamma0 = 2 U S CL / (pi b), |2y/b| <= 0.9"},
      {"closure_int_omega", "<= 1e-10 |bound| (prescribed wake): bound + shed integrate to zero"},
      {"tolerance.cl", tol_cl},
      {"tolerance.cdi", tol_cdi},
      {"tolerance.gamma", tol_g}};
  ctx.result.passed = ok;
}

void elliptic_kind(scenario::Kind& k, std::int64_t n, std::int64_t n_coarse,
                   const std::string& wake, double spans) {
  k.validation = true;
  wing_keys(k.schema, 8.0, n, wake, spans);
  k.schema.integer("resolution.coarse_n_per_span", n_coarse, {0, 1024},
                   "the coarser of the two resolutions, h = b / n (0: n_per_span / 2)");
  k.schema.real("wing.second_aspect_ratio", 6.0, {1, 50}, "", "the second wing of the case");
  k.schema.real("tolerance.cl", 0.02, Schema::positive(), "", "relative, C_L vs Prandtl");
  k.schema.real("tolerance.cdi", 0.05, Schema::positive(), "", "relative, C_Di vs Prandtl");
  k.schema.real("tolerance.gamma", 0.03, Schema::positive(), "",
                "max |Gamma - elliptic| / Gamma0 for |2y/b| <= 0.9");
  k.run = run_elliptic;
}

FLAPSIM_REGISTER_KIND(elliptic_wing, [] {
  scenario::Kind k;
  k.name = "elliptic-wing";
  k.summary =
      "Elliptic wing, thin-airfoil polar: C_L, C_Di, Gamma(y) vs Prandtl at two resolutions";
  elliptic_kind(k, 96, 48, "prescribed", 5.0);
  return k;
}());

// The same wings immersed in the VPM flow (h = b/48 and b/64, 3 spans; 17 min on 2 busy cores).
FLAPSIM_REGISTER_KIND(elliptic_wing_vpm, [] {
  scenario::Kind k;
  k.name = "elliptic-wing-vpm";
  k.summary = "Elliptic wings in the VPM flow: C_L, C_Di, Gamma(y) vs Prandtl, b/48 and b/64";
  elliptic_kind(k, 64, 48, "vpm", 3.0);
  return k;
}());

// ---- ll-remap ---------------------------------------------------------------------------------
void run_remap(const Params& prm, scenario::RunContext& ctx) {
  WingConfig c = wing_config(prm);
  c.name = "fixed";
  c.remap_wake_field = true;
  const WingOutcome a = run_wing(c, ctx, true);
  c.name = "remapped";
  c.remap = true;
  const WingOutcome r = run_wing(c, ctx, true);
  double du = 0, umax = 0;
  for (std::size_t k = 0; k < a.probe_u.size(); ++k) {
    du = std::max(du, (a.probe_u[k] - r.probe_u[k]).norm());
    umax = std::max(umax, a.probe_u[k].norm());
  }
  double dcl_t = 0;  // largest C_L difference over the whole run after the first 5 steps
  for (std::size_t i = 5; i < a.cl_t.size(); ++i)
    dcl_t = std::max(dcl_t, std::abs(r.cl_t[i] - a.cl_t[i]) / std::abs(a.cl));
  auto& M = ctx.result.metrics;
  M["fixed"] = outcome_json(a);
  M["remapped"] = outcome_json(r);
  M["CL_rel_diff"] = std::abs(r.cl / a.cl - 1);
  M["CDi_rel_diff"] = std::abs(r.cdi / a.cdi - 1);
  M["CL_history_max_rel_diff"] = dcl_t;
  M["wake_probe_max_rel_diff"] = du / umax;
  const double tol = prm.real("tolerance.force"), tolw = prm.real("tolerance.wake");
  bool wake_ok = du / umax <= tolw;
  if (a.has_integrals) {  // VPM: the whole wake, as the flow solver holds it
    const double di = (r.impulse - a.impulse).norm() / a.impulse.norm();
    double d2 = 0, n2 = 0;
    for (std::size_t q = 0; q < a.omega.size(); ++q) {
      d2 += (r.omega[q] - a.omega[q]) * (r.omega[q] - a.omega[q]);
      n2 += a.omega[q] * a.omega[q];
    }
    M["wake_impulse_rel_diff"] = di;
    M["wake_vorticity_L2_rel_diff"] = std::sqrt(d2 / n2);
    wake_ok = wake_ok && di <= tolw && std::sqrt(d2 / n2) <= prm.real("tolerance.wake_field");
  }
  ctx.result.reference = {{"forces", "remapped vs fixed within tolerance.force (relative)"},
                          {"wake",
                           "induced velocity on a rake b/2 behind the wing within "
                           "tolerance.wake of its maximum"},
                          {"tolerance.force", tol},
                          {"tolerance.wake", tolw}};
  ctx.result.passed =
      a.converged && r.converged && M["CL_rel_diff"] <= tol && M["CDi_rel_diff"] <= tol &&
      wake_ok && (c.wake != "prescribed" || r.closure.norm() <= 1e-10 * r.closure_scale + 1e-14);
  ctx.result.headline = {{"CL_rel_diff", M["CL_rel_diff"]}, {"CDi_rel_diff", M["CDi_rel_diff"]}};
}

void remap_kind(scenario::Kind& k, std::int64_t n, const std::string& wake, double spans,
                double vpm_length) {
  k.validation = true;
  wing_keys(k.schema, 8.0, n, wake, spans, vpm_length);
  k.schema.real("tolerance.force", 0.01, Schema::positive(), "", "relative force difference");
  k.schema.real("tolerance.wake", 0.01, Schema::positive(), "",
                "wake-probe velocity difference / its maximum; VPM: also the relative "
                "difference of the wake's linear impulse");
  k.schema.real("tolerance.wake_field", 0.05, Schema::positive(), "",
                "VPM: L2 norm of the nodal vorticity difference / L2 norm of the fixed wake's");
  k.run = run_remap;
}

FLAPSIM_REGISTER_KIND(ll_remap, [] {
  scenario::Kind k;
  k.name = "ll-remap";
  k.summary = "Lifting line re-discretised every step: same forces and wake (appendix B)";
  remap_kind(k, 48, "prescribed", 5.0, 3.0);
  return k;
}());

// In the VPM flow at h = b/64 (2 spans in a 2.5-span domain; ~6 min on 2 cores).
FLAPSIM_REGISTER_KIND(ll_remap_vpm, [] {
  scenario::Kind k;
  k.name = "ll-remap-vpm";
  k.summary = "Lifting line re-discretised every step in the VPM flow: same forces and wake";
  remap_kind(k, 64, "vpm", 2.0, 2.5);
  return k;
}());

// ---- impulsive-start --------------------------------------------------------------------------
/// 2-D Wagner function, R.T. Jones's approximation; s = 2 U t / c (semi-chords travelled).
double wagner(double s) { return 1 - 0.165 * std::exp(-0.0455 * s) - 0.335 * std::exp(-0.3 * s); }

void run_impulsive(const Params& prm, scenario::RunContext& ctx) {
  WingConfig c = wing_config(prm);
  c.name = "impulsive";
  const WingOutcome o = run_wing(c, ctx, true);
  const double cbar = c.b / c.AR;  // mean chord S/b
  auto& M = ctx.result.metrics;
  M["run"] = outcome_json(o);
  const double s_min = prm.real("check.s_min");
  bool monotonic = true, above_wagner = true;
  double worst_below = 0;
  nlohmann::json curve = nlohmann::json::array();
  for (std::size_t i = 0; i < o.t.size(); ++i) {
    const double s = 2 * c.U * o.t[i] / cbar, phi = o.cl_t[i] / o.cl;
    if (i % 4 == 0) curve.push_back({s, phi, wagner(s)});
    if (i > 0 && o.cl_t[i] < o.cl_t[i - 1] - 1e-12 * std::abs(o.cl)) monotonic = false;
    if (s >= s_min && phi < wagner(s)) {
      above_wagner = false;
      worst_below = std::max(worst_below, wagner(s) - phi);
    }
  }
  auto at = [&](double s) {  // normalised lift at s (linear interpolation)
    for (std::size_t i = 1; i < o.t.size(); ++i) {
      const double s1 = 2 * c.U * o.t[i] / cbar, s0 = 2 * c.U * o.t[i - 1] / cbar;
      if (s1 >= s)
        return (o.cl_t[i - 1] + (o.cl_t[i] - o.cl_t[i - 1]) * (s - s0) / (s1 - s0)) / o.cl;
    }
    return 1.0;
  };
  for (double s : {1.0, 2.0, 5.0, 10.0, 20.0, 40.0})
    M["phi_at_s" + std::to_string(static_cast<int>(s))] = {at(s), wagner(s)};
  M["curve_s_phi_wagner"] = curve;
  M["monotonic"] = monotonic;
  M["above_2d_wagner_after_s_min"] = above_wagner;
  M["max_below_wagner"] = worst_below;
  const double e_cl = std::abs(o.cl / o.cl_prandtl - 1);
  ctx.result.reference = {
      {"steady", "C_L within tolerance.cl of Prandtl 2 pi alpha/(1 + 2/AR)"},
      {"build-up",
       "monotonic; for s = 2Ut/c >= check.s_min at or above the 2-D Wagner function "
       "(R.T. Jones approx.): a finite wing's shed wake lowers the lift less than in 2-D"},
      {"tolerance.cl", prm.real("tolerance.cl")}};
  ctx.result.passed = o.converged && monotonic && above_wagner && e_cl <= prm.real("tolerance.cl");
  ctx.result.headline = {
      {"phi_s5", at(5.0)}, {"wagner_s5", wagner(5.0)}, {"CL/CL_prandtl", o.cl / o.cl_prandtl}};
}

void impulsive_kind(scenario::Kind& k, std::int64_t n, const std::string& wake, double spans) {
  k.validation = true;
  wing_keys(k.schema, 8.0, n, wake, spans);
  k.schema.real("tolerance.cl", 0.02, Schema::positive(), "", "steady C_L vs Prandtl, relative");
  k.schema.real("check.s_min", 4.0, Schema::nonneg(), "",
                "s = 2Ut/c from which the lift must be at or above the 2-D Wagner function");
  k.run = run_impulsive;
}

FLAPSIM_REGISTER_KIND(impulsive_start, [] {
  scenario::Kind k;
  k.name = "impulsive-start";
  k.summary = "Impulsively started elliptic wing: lift build-up vs Wagner, steady vs Prandtl";
  impulsive_kind(k, 48, "prescribed", 5.0);
  return k;
}());

// In the VPM flow at h = b/48 (3 spans; ~5 min on 2 cores).
FLAPSIM_REGISTER_KIND(impulsive_start_vpm, [] {
  scenario::Kind k;
  k.name = "impulsive-start-vpm";
  k.summary = "Impulsively started elliptic wing in the VPM flow: lift build-up vs Wagner";
  impulsive_kind(k, 48, "vpm", 3.0);
  return k;
}());

}  // namespace
}  // namespace flapsim::cases
