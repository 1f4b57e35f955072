#include "flapsim/control/sensitivity.hpp"

#include <cmath>
#include <string>

#include <Eigen/QR>

#include "flapsim/core/error.hpp"

namespace flapsim::control {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  FLAPSIM_CHECK(x.size() == y.size(), "fit_line: x and y differ in size");
  const std::size_t n = x.size();
  FLAPSIM_CHECK(n >= 2, "fit_line: needs at least two points");
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= n, my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  FLAPSIM_CHECK(sxx > 0, "fit_line: all x values are equal");
  LineFit f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double sse = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = y[i] - f.intercept - f.slope * x[i];
    sse += r * r;
  }
  f.r2 = syy > 0 ? 1 - sse / syy : 1;
  f.slope_stderr = n > 2 ? std::sqrt(sse / (n - 2) / sxx) : 0;
  return f;
}

Sensitivity sensitivity_matrix(const std::vector<Sweep>& sweeps, int n_parameters) {
  FLAPSIM_CHECK(n_parameters > 0, "sensitivity_matrix: no parameters");
  FLAPSIM_CHECK(static_cast<int>(sweeps.size()) == n_parameters,
                "sensitivity_matrix: one sweep per parameter is needed");
  FLAPSIM_CHECK(!sweeps.empty() && !sweeps[0].forces.empty(), "sensitivity_matrix: empty sweep");
  const int n_out = static_cast<int>(sweeps[0].forces[0].size());
  Sensitivity s;
  s.S = MatX::Zero(n_out, n_parameters);
  s.fits.assign(n_parameters, {});
  std::vector<bool> seen(n_parameters, false);
  for (const Sweep& sw : sweeps) {
    const int p = sw.parameter;
    FLAPSIM_CHECK(p >= 0 && p < n_parameters && !seen[p], "sensitivity_matrix: sweep parameter " +
                                                              std::to_string(p) +
                                                              " out of range or swept twice");
    seen[p] = true;
    FLAPSIM_CHECK(sw.values.size() == sw.forces.size(), "sensitivity_matrix: one force per value");
    std::vector<double> y(sw.values.size());
    for (int i = 0; i < n_out; ++i) {
      for (std::size_t k = 0; k < y.size(); ++k) {
        FLAPSIM_CHECK(sw.forces[k].size() == n_out, "sensitivity_matrix: output size differs");
        y[k] = sw.forces[k][i];
      }
      const LineFit f = fit_line(sw.values, y);
      s.fits[p].push_back(f);
      s.S(i, p) = f.slope;
    }
  }
  return s;
}

MatX sensitivity_matrix_least_squares(const std::vector<VecX>& q, const std::vector<VecX>& F,
                                      const VecX& q_ref, VecX* F0) {
  FLAPSIM_CHECK(q.size() == F.size() && !q.empty(), "least squares: one output per sample");
  const int n = static_cast<int>(q_ref.size());
  const int m = static_cast<int>(F[0].size());
  const int k = static_cast<int>(q.size());
  FLAPSIM_CHECK(k >= n + 1, "least squares: needs at least n_parameters + 1 samples");
  MatX A(k, n + 1), B(k, m);
  for (int r = 0; r < k; ++r) {
    FLAPSIM_CHECK(q[r].size() == n && F[r].size() == m, "least squares: sample sizes differ");
    A(r, 0) = 1;
    A.row(r).tail(n) = (q[r] - q_ref).transpose();
    B.row(r) = F[r].transpose();
  }
  Eigen::ColPivHouseholderQR<MatX> qr(A);
  FLAPSIM_CHECK(qr.rank() == n + 1, "least squares: the samples do not span the parameters");
  const MatX X = qr.solve(B);  // (n+1) x m: first row F0, then S^T
  if (F0) *F0 = X.row(0).transpose();
  return X.bottomRows(n).transpose();
}

}  // namespace flapsim::control
