#include "flapsim/geometry/lifting_line.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "flapsim/core/error.hpp"

namespace flapsim::geometry {

std::vector<double> uniform_distribution(int n) {
  FLAPSIM_CHECK(n >= 3, "a lifting line needs at least 3 points, got " + std::to_string(n));
  std::vector<double> u(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) u[k] = static_cast<double>(k) / (n - 1);
  u.back() = 1.0;
  return u;
}

std::vector<Vec3> line_tangents(const std::vector<Vec3>& p, const std::vector<double>& baseline) {
  const std::size_t n = p.size();
  FLAPSIM_CHECK(n >= 2, "line tangents need at least 2 points");
  FLAPSIM_CHECK(baseline.size() == n, "line tangents need one baseline per point");
  std::vector<double> s(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) s[k] = s[k - 1] + (p[k] - p[k - 1]).norm();
  // Point at arc length x along the polyline of line points (clamped to its ends).
  auto at = [&](double x) -> Vec3 {
    if (x <= 0.0) return p.front();
    if (x >= s.back()) return p.back();
    const auto it = std::upper_bound(s.begin(), s.end(), x);
    const std::size_t i = static_cast<std::size_t>(it - s.begin()) - 1;
    const double w = (x - s[i]) / (s[i + 1] - s[i]);
    return p[i] + w * (p[i + 1] - p[i]);
  };
  std::vector<Vec3> t(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double half = 0.5 * baseline[k];
    // At the interior points, the secant across the two neighbouring segments is taken at least
    // (so that the points' own spacing bounds the baseline from below).
    const double lo = k > 0 ? std::min(s[k] - half, s[k - 1]) : 0.0;
    const double hi = k + 1 < n ? std::max(s[k] + half, s[k + 1]) : s.back();
    t[k] = (at(std::min(hi, s.back())) - at(std::max(lo, 0.0))).normalized();
  }
  return t;
}

TwistFunction linear_twist(const Vec3& a, const Vec3& b, double twist_a, double twist_b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  FLAPSIM_CHECK(l2 > 0.0, "linear_twist: the two points coincide");
  return [=](const Vec3& x) {
    const double s = std::clamp((x - a).dot(ab) / l2, 0.0, 1.0);
    return twist_a + s * (twist_b - twist_a);
  };
}

namespace {

void check_distribution(const std::vector<double>& u) {
  FLAPSIM_CHECK(u.size() >= 3,
                "a lifting line needs at least 3 points, got " + std::to_string(u.size()));
  FLAPSIM_CHECK(u.front() == 0.0 && u.back() == 1.0, "distribution must run from 0 to 1");
  for (std::size_t k = 1; k < u.size(); ++k)
    FLAPSIM_CHECK(u[k] > u[k - 1], "distribution must be strictly increasing");
}

// Sections and residuals for the unknowns d (size N-1); see the header for the definitions.
struct Sections {
  std::vector<double> a, b;
  std::vector<Vec3> leading, trailing, pos;
  VecX r;
};

void evaluate(const WingContour& c, const std::vector<double>& u, double beta, const VecX& d,
              Sections& s) {
  const std::size_t n = u.size();
  s.a.resize(n);
  s.b.resize(n);
  s.leading.resize(n);
  s.trailing.resize(n);
  s.pos.resize(n);
  const double m0 = 0.5 * std::abs(d[0]);
  for (std::size_t k = 0; k < n; ++k) {
    if (k + 1 < n) {
      const double m = m0 + (1.0 - m0) * u[k];
      s.a[k] = m - 0.5 * d[static_cast<Eigen::Index>(k)];
      s.b[k] = m + 0.5 * d[static_cast<Eigen::Index>(k)];
    } else {
      s.a[k] = s.b[k] = 1.0;
    }
    s.leading[k] = point_at(c.leading_edge, s.a[k]);
    s.trailing[k] = point_at(c.trailing_edge, s.b[k]);
    s.pos[k] = 0.75 * s.leading[k] + 0.25 * s.trailing[k];
  }
  std::vector<double> ell(n);
  for (std::size_t k = 0; k < n; ++k) ell[k] = beta * (s.trailing[k] - s.leading[k]).norm();
  const std::vector<Vec3> t = line_tangents(s.pos, ell);
  s.r.resize(static_cast<Eigen::Index>(n - 1));
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Vec3 ch = s.trailing[k] - s.leading[k];
    const double len = ch.norm();
    s.r[static_cast<Eigen::Index>(k)] = len > 0.0 ? ch.dot(t[k]) / len : 0.0;
  }
}

LiftingLine assemble(const Sections& s, const std::vector<double>& u, double beta,
                     const TwistFunction& twist, WingSide side) {
  const double hand = side == WingSide::kRight ? 1.0 : -1.0;
  const std::size_t n = u.size();
  std::vector<double> ell(n);
  for (std::size_t k = 0; k < n; ++k) ell[k] = beta * (s.trailing[k] - s.leading[k]).norm();
  const std::vector<Vec3> t = line_tangents(s.pos, ell);
  LiftingLine line;
  line.points.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    LinePoint& p = line.points[k];
    p.position = s.pos[k];
    p.leading = s.leading[k];
    p.trailing = s.trailing[k];
    p.a = s.a[k];
    p.b = s.b[k];
    p.u = u[k];
    p.line_dir = t[k];
    const Vec3 ch = s.trailing[k] - s.leading[k];
    if (k + 1 < n) {
      p.chord = ch.norm();
      p.chord_dir = ch / p.chord;
      line.max_residual = std::max(line.max_residual, std::abs(p.chord_dir.dot(t[k])));
    } else {
      // Tip (zero chord): the neighbour's chord direction made orthogonal to the tangent.
      p.chord = 0.0;
      const Vec3 c0 = line.points[k - 1].chord_dir;
      p.chord_dir = (c0 - c0.dot(t[k]) * t[k]).normalized();
    }
  }
  // Twist last, so that the tip's chord direction (taken from its neighbour) is twisted once.
  for (std::size_t k = 0; k < n; ++k) {
    LinePoint& p = line.points[k];
    p.twist = twist ? twist(p.position) : 0.0;
    if (p.twist != 0.0) p.chord_dir = Eigen::AngleAxisd(hand * p.twist, t[k]) * p.chord_dir;
    p.up_dir = hand * p.chord_dir.cross(t[k]).normalized();
  }
  return line;
}

double max_abs(const VecX& r) { return r.allFinite() ? r.cwiseAbs().maxCoeff() : INFINITY; }

// Levenberg-Marquardt iterations on the residuals for the unknowns d (size N-1), from d.
// Iterates are kept inside the contour (|d_k| <= 2 min(m_k, 1 - m_k)). Returns the number of
// iterations; s holds the evaluation at the returned d.
int solve(const WingContour& contour, const std::vector<double>& u, double baseline, double tol,
          int max_it, VecX& d, Sections& s) {
  const Eigen::Index m = d.size();
  Sections sp;
  auto keep_inside = [&](VecX& x) {
    const double m0 = std::min(0.5 * std::abs(x[0]), 1.0);
    for (Eigen::Index k = 1; k < m; ++k) {
      const double mk = m0 + (1.0 - m0) * u[static_cast<std::size_t>(k)];
      const double lim = 2.0 * std::min(mk, 1.0 - mk);
      x[k] = std::clamp(x[k], -lim, lim);
    }
  };
  evaluate(contour, u, baseline, d, s);
  MatX jac(m, m);
  constexpr double kEps = 1e-7;  // finite-difference step in d (d is O(0.1))
  double mu = 1e-6;              // Levenberg-Marquardt damping (relative to diag(J^T J))
  int it = 0;
  while (max_abs(s.r) > tol && it < max_it) {
    ++it;
    for (Eigen::Index j = 0; j < m; ++j) {
      VecX dp = d;
      dp[j] += kEps;
      evaluate(contour, u, baseline, dp, sp);
      jac.col(j) = (sp.r - s.r) / kEps;
    }
    const MatX jtj = jac.transpose() * jac;
    const VecX g = jac.transpose() * s.r;
    const double merit = s.r.squaredNorm();
    bool improved = false;
    for (int attempt = 0; attempt < 40 && !improved; ++attempt) {
      MatX a = jtj;
      a.diagonal().array() += mu * (jtj.diagonal().array() + 1e-12);
      const VecX step = a.ldlt().solve(-g);
      VecX trial = d + step;
      keep_inside(trial);
      evaluate(contour, u, baseline, trial, sp);
      if (step.allFinite() && sp.r.allFinite() && sp.r.squaredNorm() < merit) {
        d = trial;
        std::swap(s, sp);
        improved = true;
        mu = std::max(mu / 4.0, 1e-12);
      } else {
        mu *= 4.0;
      }
    }
    if (!improved) break;
  }
  return it;
}

// d on distribution v, interpolated linearly in u from a solution du on distribution u (the
// root value d_0 is carried over; the tip has no unknown, d = 0 there).
VecX interpolate_d(const std::vector<double>& u, const VecX& du, const std::vector<double>& v) {
  VecX dv(static_cast<Eigen::Index>(v.size()) - 1);
  dv[0] = du[0];
  auto at = [&](std::size_t k) {
    return k + 1 < u.size() ? du[static_cast<Eigen::Index>(k)] : 0.0;
  };
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {
    const auto it = std::upper_bound(u.begin(), u.end(), v[k]);
    const std::size_t i =
        std::min<std::size_t>(static_cast<std::size_t>(it - u.begin()), u.size() - 1);
    const double w = (v[k] - u[i - 1]) / (u[i] - u[i - 1]);
    dv[static_cast<Eigen::Index>(k)] = (1 - w) * at(i - 1) + w * at(i);
  }
  return dv;
}

}  // namespace

LiftingLine first_guess_line(const WingContour& contour, const std::vector<double>& distribution,
                             double tangent_baseline) {
  const double baseline = tangent_baseline;
  check_distribution(distribution);
  const std::size_t n = distribution.size();
  Sections s;
  s.a = s.b = distribution;
  s.leading.resize(n);
  s.trailing.resize(n);
  s.pos.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    s.leading[k] = point_at(contour.leading_edge, s.a[k]);
    s.trailing[k] = point_at(contour.trailing_edge, s.b[k]);
    s.pos[k] = 0.75 * s.leading[k] + 0.25 * s.trailing[k];
  }
  return assemble(s, distribution, baseline, {}, WingSide::kRight);
}

LiftingLine extract_lifting_line(const WingContour& contour, const ExtractionOptions& options) {
  const std::vector<double> u =
      options.distribution.empty() ? uniform_distribution(options.n_points) : options.distribution;
  check_distribution(u);
  FLAPSIM_CHECK(options.tolerance > 0.0, "extraction tolerance must be positive");
  FLAPSIM_CHECK(options.max_iterations >= 1, "extraction needs max_iterations >= 1");
  FLAPSIM_CHECK(options.tangent_baseline >= 0.0, "extraction needs tangent_baseline >= 0");
  const double baseline = options.tangent_baseline;

  Sections s;
  int total = 0;
  VecX d;
  bool done = false;
  if (options.warm_start && options.warm_start->points.size() >= 2) {
    // Previous sections as d(u) = b - a, interpolated linearly in u (d_0 from its root).
    const auto& w = options.warm_start->points;
    std::vector<double> wu(w.size());
    VecX wd(static_cast<Eigen::Index>(w.size()) - 1);
    for (std::size_t k = 0; k < w.size(); ++k) wu[k] = w[k].u;
    for (std::size_t k = 0; k + 1 < w.size(); ++k)
      wd[static_cast<Eigen::Index>(k)] = w[k].b - w[k].a;
    d = interpolate_d(wu, wd, u);
    total += solve(contour, u, baseline, options.tolerance, options.max_iterations, d, s);
    done = max_abs(s.r) <= options.tolerance;
  }
  // Grid sequencing: solve on 5, 9, 17, ... uniform points (from the paper's first guess d = 0
  // on the coarsest), interpolate each solution to the next level as its starting point, and
  // finish on the requested distribution. The root unknown d_0 enters through |d_0| (the root
  // section pivots on the shoulder for d_0 > 0 and on the trailing root point for d_0 < 0), so
  // from d_0 = 0 the finite-difference Jacobian sees only the d_0 > 0 branch; if that start
  // fails, the sequence is repeated with the root started on the other branch (d_0 = -h_0).
  for (const double d0 : {0.0, -options.root_start, options.root_start}) {
    if (done) break;
    std::vector<std::vector<double>> levels;
    for (int n = 5; n < static_cast<int>(u.size()); n = 2 * n - 1)
      levels.push_back(uniform_distribution(n));
    levels.push_back(u);
    d = VecX::Zero(static_cast<Eigen::Index>(levels.front().size()) - 1);
    d[0] = d0;
    for (std::size_t l = 0; l < levels.size(); ++l) {
      if (l > 0) d = interpolate_d(levels[l - 1], d, levels[l]);
      const bool last = l + 1 == levels.size();
      // Coarse levels only need to be close: 1e-6 is well inside the fast-convergence basin.
      const double tol = last ? options.tolerance : std::max(options.tolerance, 1e-6);
      total += solve(contour, levels[l], baseline, tol, options.max_iterations, d, s);
    }
    done = max_abs(s.r) <= options.tolerance;
    if (options.root_start <= 0.0) break;
  }
  const double res = max_abs(s.r);
  if (!(res <= options.tolerance)) {
    Eigen::Index kw = 0;
    if (s.r.allFinite()) s.r.cwiseAbs().maxCoeff(&kw);
    std::ostringstream msg;
    msg << "no convergence: max |chord . line| = " << res << " > tolerance " << options.tolerance
        << " at point " << kw << " of " << u.size() << " (leading edge at " << s.a[kw]
        << ", trailing edge at " << s.b[kw] << " of their lengths) after " << total
        << " iterations";

    throw RunError(-1, "lifting-line extraction", msg.str());
  }
  constexpr double kInside = 1e-9;  // round-off allowance on the edge parameters
  for (std::size_t k = 0; k < u.size(); ++k) {
    if (s.a[k] < -kInside || s.a[k] > 1 + kInside || s.b[k] < -kInside || s.b[k] > 1 + kInside) {
      std::ostringstream msg;
      msg << "section " << k << " leaves the wing contour (a = " << s.a[k] << ", b = " << s.b[k]
          << ")";
      throw RunError(-1, "lifting-line extraction", msg.str());
    }
  }
  LiftingLine line = assemble(s, u, baseline, options.twist, options.side);
  line.iterations = total;
  return line;
}

}  // namespace flapsim::geometry
