#include "flapsim/validation/ibis_fixed_check.hpp"

#include <cmath>

namespace flapsim::validation {

double relative_difference(const coupling::PeriodMean& a, const coupling::PeriodMean& b) {
  const double scale = std::hypot(b.FX, b.FZ);
  return std::hypot(a.FX - b.FX, a.FZ - b.FZ) / scale;
}

FlappingChecks check_flapping(const coupling::RunResult& a, const FlappingTolerances& tol) {
  FlappingChecks c;
  const auto& P = a.periods;
  if (P.size() >= 2) c.periodicity_rel = relative_difference(P.back(), P[P.size() - 2]);
  c.enough_periods = P.size() >= 5;
  // Lift peak phase and downstroke thrust over the last period.
  const auto& L = a.last;
  std::size_t imax = 0;
  double fx_down = 0;
  int n_down = 0;
  for (std::size_t i = 0; i < L.FZ.size(); ++i) {
    if (-L.FZ[i] > -L.FZ[imax]) imax = i;
    double ph = L.t_over_T[i] - std::floor(L.t_over_T[i]);  // [0, 1)
    if (ph >= 0.5) ph -= 1.0;                               // [-0.5, 0.5): 0 = mid-downstroke
    if (std::abs(ph) <= 0.25) fx_down += L.FX[i], ++n_down;
  }
  double ph_peak = L.FZ.empty() ? 1.0 : L.t_over_T[imax] - std::floor(L.t_over_T[imax]);
  if (ph_peak >= 0.5) ph_peak -= 1.0;
  c.lift_peak_phase = ph_peak;
  c.FX_mean_downstroke = n_down ? fx_down / n_down : 0.0;
  c.completed = a.status == coupling::Status::ok;
  c.periodic = c.enough_periods && c.periodicity_rel < tol.periodic;
  c.lift_peak = std::abs(ph_peak) < tol.peak_phase;
  c.thrust = n_down > 0 && fx_down > 0;
  c.passed = c.completed && c.periodic && c.lift_peak && c.thrust;
  return c;
}

ResolutionChecks check_resolution(const coupling::RunResult& a, const coupling::RunResult& b,
                                  const FlappingTolerances& tol) {
  ResolutionChecks c;
  if (a.periods.empty() || b.periods.empty()) return c;
  const coupling::PeriodMean& L = a.periods.back();
  const coupling::PeriodMean& B = b.periods.back();
  // Each of F_X, F_Z, M_Y against its own magnitude at h (the strictest reading of "the
  // period-averaged forces differ by < 5 %"), and |dF| / |F| of the (X, Z) force.
  c.FX = std::abs(L.FX - B.FX) / std::abs(L.FX);
  c.FZ = std::abs(L.FZ - B.FZ) / std::abs(L.FZ);
  c.MY = std::abs(L.MY - B.MY) / std::abs(L.MY);
  c.P = std::abs(L.P - B.P) / std::abs(L.P);
  c.force = relative_difference(L, B);
  c.passed = b.status == coupling::Status::ok && b.periods.size() == a.periods.size() &&
             c.FX < tol.resolution && c.FZ < tol.resolution && c.MY < tol.resolution;
  return c;
}

}  // namespace flapsim::validation
