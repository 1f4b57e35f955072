// The lifting-line validation cases: runs and verdicts (wing_cases.hpp).
#include "flapsim/validation/wing_cases.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "flapsim/core/error.hpp"

namespace flapsim::validation {

bool vorticity_closes(const WingOutcome& o) {
  return o.closure.norm() <= kClosureTolerance * o.closure_scale + 1e-14;
}

// ---- elliptic wing ------------------------------------------------------------------------------
std::string elliptic_wing_label(double aspect_ratio, int n_per_span) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, aspect_ratio);  // shortest round trip
  return "AR" + std::string(buf, r.ptr) + "_n" + std::to_string(n_per_span);
}

EllipticWingResult run_elliptic_wing(const EllipticWingCase& c, io::Output& out,
                                     io::Progress& progress) {
  FLAPSIM_CHECK(
      std::is_sorted(c.n_per_span.begin(), c.n_per_span.end()) &&
          std::adjacent_find(c.n_per_span.begin(), c.n_per_span.end()) == c.n_per_span.end(),
      "elliptic wing: resolutions must increase");
  std::set<std::string> labels;
  for (double ar : c.aspect_ratios)
    FLAPSIM_CHECK(labels.insert(elliptic_wing_label(ar, 0)).second,
                  "elliptic wing: aspect ratios must differ");
  EllipticWingResult res;
  bool ok = true;
  for (double ar : c.aspect_ratios) {
    double prev_cl_err = -1, prev_cdi_err = -1;
    for (int n : c.n_per_span) {
      WingSpec w = c.wing;
      w.aspect_ratio = ar;
      w.n_per_span = n;
      w.name = elliptic_wing_label(ar, n);
      EllipticWingRun run{w.name, n == c.n_per_span.back(), prev_cl_err >= 0, true,
                          run_wing(w, out, progress)};
      const WingOutcome& o = run.outcome;
      const double e_cl = std::abs(o.cl / o.cl_prandtl - 1),
                   e_cdi = std::abs(o.cdi / o.cdi_prandtl - 1);
      ok = ok && o.converged;
      // Closure is exact with the prescribed wake; with the VPM the flow solver's own
      // discretisation (stretching, reprojection, edges) changes int omega: reported only.
      if (w.wake.model == WakeModel::Prescribed) ok = ok && vorticity_closes(o);
      if (run.finest)
        ok = ok && e_cl <= c.tol_cl && e_cdi <= c.tol_cdi && o.gamma_err <= c.tol_gamma;
      if (run.refined) {  // refining must reduce both errors (convergence)
        run.converging = e_cl < prev_cl_err && e_cdi < prev_cdi_err;
        ok = ok && run.converging;
      }
      prev_cl_err = e_cl;
      prev_cdi_err = e_cdi;
      res.runs.push_back(std::move(run));
    }
  }
  res.passed = ok;
  return res;
}

// ---- line remap -----------------------------------------------------------------------------
LineRemapResult run_line_remap(const LineRemapCase& c, io::Output& out, io::Progress& progress) {
  LineRemapResult res;
  WingSpec w = c.wing;
  w.name = "fixed";
  w.keep_wake_field = true;
  w.remap = false;
  res.fixed = run_wing(w, out, progress);
  w.name = "remapped";
  w.remap = true;
  res.remapped = run_wing(w, out, progress);
  const WingOutcome &a = res.fixed, &r = res.remapped;
  double du = 0, umax = 0;
  for (std::size_t k = 0; k < a.probe_u.size(); ++k) {
    du = std::max(du, (a.probe_u[k] - r.probe_u[k]).norm());
    umax = std::max(umax, a.probe_u[k].norm());
  }
  double dcl_t = 0;  // largest C_L difference over the whole run after the first 5 steps
  for (std::size_t i = 5; i < a.cl_t.size(); ++i)
    dcl_t = std::max(dcl_t, std::abs(r.cl_t[i] - a.cl_t[i]) / std::abs(a.cl));
  res.cl_rel_diff = std::abs(r.cl / a.cl - 1);
  res.cdi_rel_diff = std::abs(r.cdi / a.cdi - 1);
  res.cl_history_max_rel_diff = dcl_t;
  res.wake_probe_max_rel_diff = du / umax;
  bool wake_ok = du / umax <= c.tol_wake;
  if (a.has_integrals) {  // VPM: the whole wake, as the flow solver holds it
    double d2 = 0, n2 = 0;
    for (std::size_t q = 0; q < a.omega.size(); ++q) {
      d2 += (r.omega[q] - a.omega[q]) * (r.omega[q] - a.omega[q]);
      n2 += a.omega[q] * a.omega[q];
    }
    res.has_wake_field = true;
    res.wake_impulse_rel_diff = (r.impulse - a.impulse).norm() / a.impulse.norm();
    res.wake_vorticity_l2_rel_diff = std::sqrt(d2 / n2);
    wake_ok = wake_ok && res.wake_impulse_rel_diff <= c.tol_wake &&
              res.wake_vorticity_l2_rel_diff <= c.tol_wake_field;
  }
  res.passed = a.converged && r.converged && res.cl_rel_diff <= c.tol_force &&
               res.cdi_rel_diff <= c.tol_force && wake_ok &&
               (c.wing.wake.model != WakeModel::Prescribed || vorticity_closes(r));
  return res;
}

// ---- impulsive start ----------------------------------------------------------------------------
double wagner(double s) { return 1 - 0.165 * std::exp(-0.0455 * s) - 0.335 * std::exp(-0.3 * s); }

ImpulsiveStartResult run_impulsive_start(const ImpulsiveStartCase& c, io::Output& out,
                                         io::Progress& progress) {
  WingSpec w = c.wing;
  w.name = "impulsive";
  ImpulsiveStartResult res;
  res.run = run_wing(w, out, progress);
  const WingOutcome& o = res.run;
  const double U = w.speed_m_s, cbar = w.span_m / w.aspect_ratio;  // mean chord S/b
  for (std::size_t i = 0; i < o.t.size(); ++i) {
    const double s = 2 * U * o.t[i] / cbar, phi = o.cl_t[i] / o.cl;
    if (i % 4 == 0) res.curve.push_back({s, phi, wagner(s)});
    if (i > 0 && o.cl_t[i] < o.cl_t[i - 1] - 1e-12 * std::abs(o.cl)) res.monotonic = false;
    if (s >= c.s_min && phi < wagner(s)) {
      res.above_wagner = false;
      res.max_below_wagner = std::max(res.max_below_wagner, wagner(s) - phi);
    }
  }
  auto at = [&](double s) {  // normalised lift at s (linear interpolation)
    for (std::size_t i = 1; i < o.t.size(); ++i) {
      const double s1 = 2 * U * o.t[i] / cbar, s0 = 2 * U * o.t[i - 1] / cbar;
      if (s1 >= s)
        return (o.cl_t[i - 1] + (o.cl_t[i] - o.cl_t[i - 1]) * (s - s0) / (s1 - s0)) / o.cl;
    }
    return 1.0;
  };
  for (double s : {1.0, 2.0, 5.0, 10.0, 20.0, 40.0}) res.samples.push_back({s, at(s), wagner(s)});
  const double e_cl = std::abs(o.cl / o.cl_prandtl - 1);
  res.passed = o.converged && res.monotonic && res.above_wagner && e_cl <= c.tol_cl;
  return res;
}

}  // namespace flapsim::validation
