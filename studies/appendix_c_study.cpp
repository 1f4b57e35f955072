// Study (not a test): the literal point-by-point iteration of the paper's appendix C on the
// synthetic wings, to compare with extract_lifting_line (docs/geometry.md). For every point
// k = 1..N-2 at once (Jacobi): tangent t_k from the two neighbours, section = where the plane
// through P_k orthogonal to t_k cuts the edges (the crossing nearest the previous section end),
// P_k moved to its quarter chord, under-relaxed by omega. Root (quarter of the root chord) and
// tip fixed. Prints the residual max_k |chord . t_k| after a given number of sweeps. Then
// compares extract_lifting_line with tangent_baseline = 0 (neighbours' secant, the literal
// definition) and 1 (one chord, the default): failures per N over the 72 test poses, and the
// differences between the two lines where both converge.
// Usage: geometry_appendix_c_study [omega] [sweeps]   (built in build/<preset>/studies/)
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "flapsim/core/error.hpp"
#include "flapsim/geometry/lifting_line.hpp"
#include "synthetic_wing.hpp"

using namespace flapsim;
using namespace flapsim::geometry;

namespace {
std::optional<Vec3> cut(const Polyline& line, const Vec3& x, const Vec3& n, const Vec3& near) {
  std::optional<Vec3> best;
  for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
    const double s0 = (line.points[i] - x).dot(n), s1 = (line.points[i + 1] - x).dot(n);
    if ((s0 > 0 && s1 > 0) || (s0 < 0 && s1 < 0) || s0 == s1) continue;
    const Vec3 c = line.points[i] + s0 / (s0 - s1) * (line.points[i + 1] - line.points[i]);
    if (!best || (c - near).norm() < (*best - near).norm()) best = c;
  }
  return best;
}

// Returns the residual after `sweeps` sweeps (or -1 if a plane missed an edge: broken).
double relax(const WingContour& c, int n, double omega, int sweeps) {
  const auto u = uniform_distribution(n);
  std::vector<Vec3> l(n), t(n), p(n);
  for (int k = 0; k < n; ++k) {
    l[k] = point_at(c.leading_edge, u[k]);
    t[k] = point_at(c.trailing_edge, u[k]);
    p[k] = 0.75 * l[k] + 0.25 * t[k];
  }
  auto residual = [&] {
    double r = 0;
    for (int k = 1; k + 1 < n; ++k)
      r = std::max(r, std::abs((t[k] - l[k]).normalized().dot((p[k + 1] - p[k - 1]).normalized())));
    return r;
  };
  for (int it = 0; it < sweeps; ++it) {
    std::vector<Vec3> pn = p, ln = l, tn = t;
    for (int k = 1; k + 1 < n; ++k) {
      const Vec3 tan = (p[k + 1] - p[k - 1]).normalized();
      const auto a = cut(c.leading_edge, p[k], tan, l[k]);
      const auto b = cut(c.trailing_edge, p[k], tan, t[k]);
      if (!a || !b) return -1;
      ln[k] = *a;
      tn[k] = *b;
      pn[k] = (1 - omega) * p[k] + omega * (0.75 * *a + 0.25 * *b);
    }
    p = pn;
    l = ln;
    t = tn;
    if (!std::isfinite(residual())) return -1;
  }
  return residual();
}
}  // namespace

int main(int argc, char** argv) {
  const double omega = argc > 1 ? std::atof(argv[1]) : 1.0;
  const int sweeps = argc > 2 ? std::atoi(argv[2]) : 1000;
  std::printf(
      "appendix C relaxation, omega = %.2f, %d sweeps: residual max|c.t| per pose "
      "(paper gait, 24 phases; -1 = a section plane left the wing)\n",
      omega, sweeps);
  for (int n : {20, 50, 200}) {
    std::printf("N = %3d:", n);
    for (int k = 0; k < 24; k += 3) {
      const WingContour c =
          build_wing_contour(testing::make_wing(testing::paper_gait_pose(k, 24)).points);
      std::printf(" %9.2e", relax(c, n, omega, sweeps));
    }
    std::printf("\n");
  }
  std::vector<testing::WingPose> poses;
  for (int k = 0; k < 24; ++k) poses.push_back(testing::paper_gait_pose(k, 24));
  for (int k = 0; k < 24; ++k) poses.push_back(testing::period_pose(k, 24));
  for (const auto& q : testing::random_poses(24)) poses.push_back(q);
  for (double beta : {0.0, 1.0}) {
    std::printf("tangent_baseline = %.0f chord: failures out of %zu poses:", beta, poses.size());
    for (int n : {20, 50, 100, 200}) {
      int fails = 0;
      for (const auto& q : poses) {
        ExtractionOptions opt;
        opt.n_points = n;
        opt.tangent_baseline = beta;
        try {
          extract_lifting_line(build_wing_contour(testing::make_wing(q).points), opt);
        } catch (const RunError&) {
          ++fails;
        }
      }
      std::printf(" N=%d: %d", n, fails);
    }
    std::printf("\n");
  }
  std::printf(
      "baseline 0 vs 1 chord, N = 20, paper gait phase k/24: max position difference / "
      "leading-edge length, chord / max chord, chord direction (deg)\n");
  for (int k = 0; k < 24; k += 2) {
    const WingContour c =
        build_wing_contour(testing::make_wing(testing::paper_gait_pose(k, 24)).points);
    ExtractionOptions o1;
    o1.n_points = 20;
    ExtractionOptions o0 = o1;
    o0.tangent_baseline = 0.0;
    const LiftingLine l1 = extract_lifting_line(c, o1);
    LiftingLine l0;
    try {
      l0 = extract_lifting_line(c, o0);
    } catch (const RunError&) {
      std::printf("  %2d: baseline 0 does not converge\n", k);
      continue;
    }
    double dp = 0, dc = 0, da = 0, cmax = 0;
    for (const auto& p : l1.points) cmax = std::max(cmax, p.chord);
    for (std::size_t i = 0; i < l1.points.size(); ++i) {
      dp = std::max(dp, (l1.points[i].position - l0.points[i].position).norm());
      dc = std::max(dc, std::abs(l1.points[i].chord - l0.points[i].chord));
      if (l1.points[i].chord > 0)
        da = std::max(da,
                      std::acos(std::min(1.0, l1.points[i].chord_dir.dot(l0.points[i].chord_dir))));
    }
    std::printf("  %2d: %.2e %.2e %.1f\n", k, dp / c.leading_edge.length(), dc / cmax,
                da * kRadToDeg);
  }
  return 0;
}
