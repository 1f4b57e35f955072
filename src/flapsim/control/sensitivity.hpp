// The sensitivity matrix S of the open-loop model, eq. 8: F_bar = S q, with
//   F_bar = [F_Z, F_X, M_Y] (N, N, N m; period-averaged over the 4th period, body held fixed)
//   q     = [q0_sY, A_sY, A_sX, q0_sZ] (rad)
// identified as in section 4.2: one sweep per gait parameter (the others at the equilibrium),
// a least-squares straight line through each force against the swept parameter, and S holding
// the slopes (figure 9). A general multivariate least-squares fit is offered for designs that
// vary several parameters at once. The sizes are not fixed to 3 x 4: any outputs x parameters.
#pragma once

#include <vector>

#include "flapsim/core/types.hpp"

namespace flapsim::control {

/// Least-squares straight line y = intercept + slope x, with its fit quality.
struct LineFit {
  double slope = 0;
  double intercept = 0;
  double r2 = 0;            ///< coefficient of determination (1 when y is exactly linear)
  double slope_stderr = 0;  ///< standard error of the slope (0 with only two points)
};
/// Needs >= 2 distinct x values.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

/// One sweep: the parameter `parameter` (index into q) takes the values `values` (rad), the
/// others stay at the equilibrium; forces[k] is the period-averaged output vector at values[k].
struct Sweep {
  int parameter = 0;
  std::vector<double> values;
  std::vector<VecX> forces;
};

/// Result of the identification: S (outputs x parameters), the fitted lines (fits[p][i] is
/// output i against parameter p) for reports and figure 9.
struct Sensitivity {
  MatX S;
  std::vector<std::vector<LineFit>> fits;
};

/// Section 4.2: column p of S = slopes of the outputs in the sweep of parameter p. Every
/// parameter in [0, n_parameters) needs exactly one sweep; throws std::invalid_argument if not.
Sensitivity sensitivity_matrix(const std::vector<Sweep>& sweeps, int n_parameters);

/// Multivariate least squares F_k = F0 + S (q_k - q_ref) over arbitrary samples (q_k, F_k);
/// returns S and writes the fitted F0. Needs a design of full column rank (>= n+1 samples).
MatX sensitivity_matrix_least_squares(const std::vector<VecX>& q, const std::vector<VecX>& F,
                                      const VecX& q_ref, VecX* F0 = nullptr);

}  // namespace flapsim::control
