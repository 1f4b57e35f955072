// A rigid elliptic wing from an impulsive start to steady state (wing_run.hpp).
#include "flapsim/validation/wing_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "flapsim/io/output.hpp"
#include "flapsim/liftingline/planform.hpp"
#include "flapsim/liftingline/solve.hpp"
#include "flapsim/polar/thin_airfoil.hpp"

namespace flapsim::validation {
namespace {

namespace ll = flapsim::liftingline;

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

}  // namespace

double prandtl_cl(double incidence_rad, double aspect_ratio) {
  return 2 * kPi * incidence_rad / (1 + 2 / aspect_ratio);
}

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

WingOutcome run_wing(const WingSpec& spec, io::Output& output, io::Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const double AR = spec.aspect_ratio, b = spec.span_m, U = spec.speed_m_s, rho = spec.density;
  const double S = b * b / AR, c0 = 4 * b / (kPi * AR);
  const double h = b / spec.n_per_span, dt = spec.cfl * h / U;
  const double qS = 0.5 * rho * U * U * S;
  ll::LineParams p;
  p.rho = rho;
  p.spacing = h;
  p.delta = spec.core_over_h * h;
  p.particle_volume = h * h * h;
  // The prescribed wake moves with the free stream, and so must the released bound line.
  if (spec.wake.model == WakeModel::Prescribed) p.convection = Vec3(-U, 0, 0);
  std::vector<ll::Line> lines(1);
  lines[0].name = spec.name;
  lines[0].polar = std::make_shared<polar::ThinAirfoilPolar>();
  const std::unique_ptr<WingWake> wake = make_wing_wake(spec.wake, b, U, h, spec.core_over_h);

  const long steps = std::lround(spec.spans * b / (U * dt));
  const std::vector<double> y_fixed = ll::cosine_stations(b, spec.n_per_span / 2);
  const double clp = prandtl_cl(spec.incidence_rad, AR);
  WingOutcome out;
  out.cl_prandtl = clp;
  out.aspect_ratio = AR;
  out.cdi_prandtl = clp * clp / (kPi * AR);
  io::CsvWriter& csv = output.timeseries(
      {"t_s", "s_chords", "CL", "CDi", "gamma_mean_m2_s", "gamma_min_m2_s", "gamma_max_m2_s",
       "Fx_N", "Fz_N", "My_Nm", "iterations", "points", "particles", "closure_y_m3_s"},
      spec.name);
  progress.start(spec.name, steps);
  std::vector<ll::VortexParticle> shed, bound;
  std::vector<double> t_int, iz_int;  // wake impulse after each step (VPM)
  for (long i = 0; i < steps; ++i) {
    const std::vector<double> y =
        spec.remap ? remapped_stations(b, spec.n_per_span / 2, i) : y_fixed;
    lines[0].geometry = ll::straight_wing(
        y, [&](double s) { return ll::elliptic_chord(s, b, c0); }, spec.incidence_rad, Vec3::Zero(),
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
    const double t = (i + 1) * dt;
    out.t.push_back(i * dt);
    out.cl_t.push_back(-R.force.z() / qS);
    out.polar_extended += R.polar_extended;
    // int omega_y of free + bound vorticity (0 for a closed field), m^3/s.
    double closure_y = wake->total_vorticity().y();
    for (const auto& q : bound) closure_y += q.alpha.y();
    csv.row({i * dt, 2 * U * i * dt / (b / AR), -R.force.z() / qS, -R.force.x() / qS, R.gamma_mean,
             R.gamma_min, R.gamma_max, R.force.x(), R.force.z(), R.moment.y(), double(r.iterations),
             double(lines[0].geometry.size()), double(wake->particles()), closure_y});
    if (i + 1 == steps) {
      // Closure: free vorticity (before it moves) + bound line.
      Vec3 ib = Vec3::Zero();
      for (const auto& q : bound) ib += q.alpha;
      out.closure = wake->total_vorticity() + ib;
      out.closure_scale = ib.norm();
      output.poly(spec.name + "_line", i, i * dt, line_poly(lines[0]));
    }
    wake->step(dt);
    if (wake->has_integrals()) {
      t_int.push_back(t);
      iz_int.push_back(wake->impulse().z());
    }
    progress.update(i + 1, t);
  }
  progress.finish();
  const ll::LineResult& R = lines[0].result;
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
    if (spec.keep_wake_field) out.omega = wake->vorticity_field();
    // Window: wake between 1 span long and its start 0.25 b before the outflow zone.
    const double ta = b / U, tb = (spec.wake.vpm_length_spans - 0.5 - 0.25) * b / U;
    out.cl_impulse = rho * fit_slope(t_int, iz_int, ta, tb) / qS;
  }
  out.steps = steps;
  out.particles = wake->particles();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace flapsim::validation
