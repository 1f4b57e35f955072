#include "flapsim/control/equilibrium.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/LU>

#include "flapsim/core/error.hpp"

namespace flapsim::control {

namespace {

// Residual measured in units of the tolerance: converged when every entry is <= 1.
double scaled_norm(const VecX& r, const VecX& tol) {
  return (r.array() / tol.array()).abs().maxCoeff();
}

}  // namespace

TrimResult trim(const ForceModel& F, const VecX& q0, const MatX& S0, const VecX& F_target, int held,
                const TrimOptions& options) {
  const int n = static_cast<int>(q0.size());
  const int m = static_cast<int>(F_target.size());
  FLAPSIM_CHECK(held >= 0 && held < n, "trim: held parameter index out of range");
  FLAPSIM_CHECK(n - 1 == m, "trim: the free parameters must be as many as the outputs");
  FLAPSIM_CHECK(S0.rows() == m && S0.cols() == n, "trim: S0 must be outputs x parameters");
  FLAPSIM_CHECK(options.tolerance.size() == m && (options.tolerance.array() > 0).all(),
                "trim: one positive tolerance per output");
  FLAPSIM_CHECK(options.max_evaluations >= 1, "trim: max_evaluations >= 1");

  std::vector<int> free;
  for (int p = 0; p < n; ++p)
    if (p != held) free.push_back(p);
  MatX J(m, m);  // Jacobian restricted to the free parameters
  for (int c = 0; c < m; ++c) J.col(c) = S0.col(free[c]);

  TrimResult res;
  res.q = q0;
  res.F = F(res.q);
  res.evaluations = 1;
  VecX r = F_target - res.F;
  double rn = scaled_norm(r, options.tolerance);
  while (rn > 1 && res.evaluations < options.max_evaluations) {
    Eigen::FullPivLU<MatX> lu(J);
    if (!lu.isInvertible())
      throw RunError(res.evaluations, "trim",
                     "the Jacobian of the free gait parameters is singular");
    VecX dq_free = lu.solve(r);
    // Backtracking: halve the Newton step while the residual grows (at most twice).
    for (int halving = 0;; ++halving) {
      VecX q = res.q;
      for (int c = 0; c < m; ++c) q[free[c]] += dq_free[c];
      const VecX Fq = F(q);
      ++res.evaluations;
      if (!Fq.allFinite()) throw RunError(res.evaluations, "trim", "force model returned NaN");
      // Broyden's rank-one update with what this evaluation taught.
      const VecX dF = Fq - res.F;
      J += (dF - J * dq_free) * dq_free.transpose() / dq_free.squaredNorm();
      const VecX rq = F_target - Fq;
      const double rqn = scaled_norm(rq, options.tolerance);
      if (rqn < rn || halving == 2 || res.evaluations >= options.max_evaluations) {
        res.q = q, res.F = Fq, r = rq, rn = rqn;
        break;
      }
      dq_free *= 0.5;
    }
  }
  res.converged = rn <= 1;
  return res;
}

MinimumPower minimum_power_equilibrium(const ForceModel& F, const PowerModel& P, const VecX& q0,
                                       const MatX& S0, const VecX& F_target, int held,
                                       const std::vector<double>& held_values,
                                       const TrimOptions& options) {
  FLAPSIM_CHECK(!held_values.empty(), "minimum_power_equilibrium: no held values");
  MinimumPower out;
  VecX q = q0;
  double best_power = std::numeric_limits<double>::infinity();
  for (double v : held_values) {
    q[held] = v;
    EquilibriumPoint pt;
    pt.held_value = v;
    pt.trim = trim(F, q, S0, F_target, held, options);
    pt.power_W = pt.trim.converged ? P(pt.trim.q) : std::numeric_limits<double>::quiet_NaN();
    if (pt.trim.converged) {
      q = pt.trim.q;  // continuation: start the next trim here
      if (pt.power_W < best_power) best_power = pt.power_W, out.best = (int)out.sweep.size();
    }
    out.sweep.push_back(pt);
  }
  if (out.best < 0)
    throw RunError(-1, "minimum_power_equilibrium", "no trim converged over the sweep");
  // Parabola through the best point and its converged neighbours (vertex estimate).
  out.vertex_value = out.sweep[out.best].held_value;
  const int b = out.best;
  if (b > 0 && b + 1 < (int)out.sweep.size() && out.sweep[b - 1].trim.converged &&
      out.sweep[b + 1].trim.converged) {
    const double x0 = out.sweep[b - 1].held_value, x1 = out.sweep[b].held_value,
                 x2 = out.sweep[b + 1].held_value;
    const double y0 = out.sweep[b - 1].power_W, y1 = out.sweep[b].power_W,
                 y2 = out.sweep[b + 1].power_W;
    const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    const double A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
    const double B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
    if (A > 0) out.vertex_value = -B / (2 * A);
  }
  return out;
}

}  // namespace flapsim::control
