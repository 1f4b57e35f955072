#include "flapsim/geometry/lifting_line.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "flapsim/core/error.hpp"
#include "synthetic_wing.hpp"

namespace flapsim::geometry {
namespace {

using testing::make_wing;
using testing::period_pose;
using testing::random_poses;
using testing::WingPose;

// All the poses the tests sweep: 24 over a period of the paper's gait (figure 6 values; folded
// to elbow -90 deg with the hand parallel to the arm at mid-upstroke), 24 over a synthetic
// period with drooping hand, and 24 random ones (elbow fold to -95 deg, wrist fold to 85 deg).
std::vector<WingPose> all_poses() {
  std::vector<WingPose> poses;
  for (int k = 0; k < 24; ++k) poses.push_back(testing::paper_gait_pose(k, 24));
  for (int k = 0; k < 24; ++k) poses.push_back(period_pose(k, 24));
  for (const WingPose& q : random_poses(24)) poses.push_back(q);
  return poses;
}

// Where the plane through x with unit normal n cuts the polyline, nearest to `near` (none if
// the plane misses it). Independent of the extraction code: signed distances per vertex, a
// vertex within `touch` (m) of the plane counting as on it (the root section passes through the
// end of the root chord, up to the solver's tolerance).
std::optional<Vec3> plane_cut(const Polyline& line, const Vec3& x, const Vec3& n, const Vec3& near,
                              double touch = 1e-9) {
  std::optional<Vec3> best;
  for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
    double s0 = (line.points[i] - x).dot(n), s1 = (line.points[i + 1] - x).dot(n);
    if (std::abs(s0) < touch) s0 = 0.0;
    if (std::abs(s1) < touch) s1 = 0.0;
    if ((s0 > 0 && s1 > 0) || (s0 < 0 && s1 < 0) || s0 == s1) continue;
    const Vec3 c = line.points[i] + s0 / (s0 - s1) * (line.points[i + 1] - line.points[i]);
    if (!best || (c - near).norm() < (*best - near).norm()) best = c;
  }
  return best;
}

struct Check {
  double orthogonality = 0;  // max |chord_dir . line_dir|
  double quarter = 0;        // max |P - (3 L_cut + T_cut)/4|, m
  double on_edges = 0;       // max distance of the section ends from the plane cuts, m
  double tangent = 0;        // max angle between line_dir and P_{k+1} - P_{k-1}, rad
};

Check check_line(const WingContour& c, const LiftingLine& line) {
  Check out;
  const auto& p = line.points;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    out.orthogonality = std::max(out.orthogonality, std::abs(p[k].chord_dir.dot(p[k].line_dir)));
    const auto l = plane_cut(c.leading_edge, p[k].position, p[k].line_dir, p[k].leading);
    const auto t = plane_cut(c.trailing_edge, p[k].position, p[k].line_dir, p[k].trailing);
    EXPECT_TRUE(l && t) << "section plane misses an edge at point " << k;
    if (!l || !t) continue;
    out.on_edges =
        std::max({out.on_edges, (*l - p[k].leading).norm(), (*t - p[k].trailing).norm()});
    out.quarter = std::max(out.quarter, (p[k].position - (0.75 * *l + 0.25 * *t)).norm());
    if (k > 0) {
      const Vec3 sec = (p[k + 1].position - p[k - 1].position).normalized();
      out.tangent = std::max(out.tangent, std::acos(std::min(1.0, sec.dot(p[k].line_dir))));
    }
  }
  // The tip is the wing tip (both edges end there), with zero chord.
  EXPECT_EQ(p.back().position, c.leading_edge.points.back());
  EXPECT_EQ(p.back().chord, 0.0);
  return out;
}

TEST(LiftingLine, OrthogonalToChordAndAtQuarterChordForManyPoses) {
  Check worst;
  for (int n : {50, 200}) {
    for (const WingPose& q : all_poses()) {
      const WingContour c = build_wing_contour(make_wing(q).points);
      ExtractionOptions opt;
      opt.n_points = n;
      const LiftingLine line = extract_lifting_line(c, opt);
      const Check r = check_line(c, line);
      worst.orthogonality = std::max(worst.orthogonality, r.orthogonality);
      worst.quarter = std::max(worst.quarter, r.quarter);
      worst.on_edges = std::max(worst.on_edges, r.on_edges);
      worst.tangent = std::max(worst.tangent, r.tangent);
    }
  }
  std::printf(
      "worst over 72 poses x {50, 200} points: |c.t| %.2e, quarter-chord %.2e m, "
      "edge %.2e m, line_dir vs neighbour secant %.2f deg\n",
      worst.orthogonality, worst.quarter, worst.on_edges, worst.tangent * kRadToDeg);
  // Orthogonality: the solver's tolerance (1e-10, the sine of the angle error).
  EXPECT_LE(worst.orthogonality, 1e-10);
  // Quarter chord, checked by cutting the edges with the plane orthogonal to line_dir: with
  // |c.t| <= 1e-10 the section ends sit at most 1e-10 x c (c < 0.3 m) off that plane, which moves
  // the cut along an edge by that over the sine of the edge-plane angle (> ~0.05 on these wings):
  // < 1e-9 m; 1e-8 m leaves room for round-off.
  EXPECT_LE(worst.on_edges, 1e-8);
  EXPECT_LE(worst.quarter, 1e-8);
  // line_dir is the secant over one chord, not the neighbours' secant: where the quarter-chord
  // points turn round the folded wrist (the leading edge turns by up to 60 deg there, plus the
  // droop) they differ by up to about half that turn. A sanity bound that line_dir is a tangent.
  EXPECT_LE(worst.tangent, 60 * kDegToRad);
}

// The line as a function of the distribution parameter u, interpolated linearly.
struct Sampled {
  Vec3 position;
  double chord;
  Vec3 chord_dir;
};
Sampled at_u(const LiftingLine& line, double u) {
  const auto& p = line.points;
  std::size_t i = 0;
  while (i + 2 < p.size() && p[i + 1].u < u) ++i;
  const double w = (u - p[i].u) / (p[i + 1].u - p[i].u);
  return {(1 - w) * p[i].position + w * p[i + 1].position,
          (1 - w) * p[i].chord + w * p[i + 1].chord,
          ((1 - w) * p[i].chord_dir + w * p[i + 1].chord_dir).normalized()};
}

TEST(LiftingLine, IndependentOfNumberOfPoints) {
  double dpos50 = 0, dchord50 = 0, dvec50 = 0, dpos100 = 0, dchord100 = 0;
  for (const WingPose& q : all_poses()) {
    const WingContour c = build_wing_contour(make_wing(q).points);
    ExtractionOptions opt;
    opt.n_points = 200;
    const LiftingLine fine = extract_lifting_line(c, opt);
    opt.n_points = 100;
    const LiftingLine mid = extract_lifting_line(c, opt);
    opt.n_points = 50;
    const LiftingLine coarse = extract_lifting_line(c, opt);
    double cmax = 0;
    for (const LinePoint& p : fine.points) cmax = std::max(cmax, p.chord);
    const double span = c.leading_edge.length();
    // Compared where the coarse line has its points, so that only the fine line is interpolated
    // (linear interpolation error ~h^2: 16x smaller on the 200-point line).
    for (const LinePoint& p : coarse.points) {
      const Sampled f = at_u(fine, p.u);
      dpos50 = std::max(dpos50, (f.position - p.position).norm() / span);
      dchord50 = std::max(dchord50, std::abs(f.chord - p.chord) / cmax);
      dvec50 = std::max(dvec50, (f.chord * f.chord_dir - p.chord * p.chord_dir).norm() / cmax);
    }
    for (const LinePoint& p : mid.points) {
      const Sampled f = at_u(fine, p.u);
      dpos100 = std::max(dpos100, (f.position - p.position).norm() / span);
      dchord100 = std::max(dchord100, std::abs(f.chord - p.chord) / cmax);
    }
  }
  std::printf(
      "50 vs 200 points: position %.2e of the leading-edge length, chord length %.2e and "
      "chord vector %.2e of the max chord; 100 vs 200: position %.2e, chord %.2e\n",
      dpos50, dchord50, dvec50, dpos100, dchord100);
  // Expected error: the line is smooth at the chord scale (tangent baseline one chord), except
  // where a section end crosses an edge vertex (wrist, feather tips) and the chord, as a
  // function of u, has a slope jump of O(1) (in chord per unit u); there the 50-point line is
  // off by up to about h_u x jump / 4 with h_u = 1/49, i.e. ~5e-3 of the chord, and the line
  // position by the chord error / 4 plus O(h^2) elsewhere: ~2e-3 of the leading-edge length.
  // The chord direction: the tangent (secant over one chord) uses points interpolated linearly
  // on the line's polyline, off by h^2 kappa / 8 with kappa up to ~1/(c/4) where the points turn
  // round the folded wrist: 3e-4 m at each end of a 0.25 m baseline on the 50-point line, a
  // tangent error of ~2e-3 rad, which the sections pivoting about the wrist amplify about
  // (3c/4)/(c/4) = 3 times: ~7e-3 of the chord vector; the tolerance is twice that.
  EXPECT_LE(dpos50, 3e-3);
  EXPECT_LE(dchord50, 5e-3);
  EXPECT_LE(dvec50, 1.5e-2);
  // And refinement does not make it worse (the line converges).
  EXPECT_LE(dpos100, dpos50);
  EXPECT_LE(dchord100, 5e-3);
}

// Triangle wing: straight leading edge from the shoulder to the tip, straight unswept trailing
// edge from the root to the tip. By similarity about the tip V, the exact line is the straight
// ray from V whose orthogonal sections meet the edges with L - P and T - P in the ratio 1:3:
// 0.75 tan(th_L - phi) + 0.25 tan(th_T - phi) = 0 (angles of the edges and the ray at V).
TEST(LiftingLine, StraightOnTriangleWingAsAnalytic) {
  const double c0 = 0.3, span = 0.6;
  const Vec3 s(0, 0, 0), v(-c0, span, 0);
  WingPoints w;
  w.shoulder = s;
  w.wrist = s + 0.45 * (v - s);
  w.hand_tip = s + 0.6 * (v - s);
  w.body_forward = Vec3::UnitX();
  for (double f : {0.1, 0.3, 0.5, 0.7, 0.9, 1.0}) w.feather_tips.push_back(Vec3(-c0, f * span, 0));
  const WingContour c = build_wing_contour(w);
  const double th_l = std::atan2((s - v).x(), -(s - v).y());  // angle from -Y toward +X
  const double th_t = 0.0;
  double lo = th_t, hi = th_l;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double g = 0.75 * std::tan(th_l - mid) + 0.25 * std::tan(th_t - mid);
    (g > 0 ? lo : hi) = mid;
  }
  const double phi = 0.5 * (lo + hi);
  const Vec3 w_ray(std::sin(phi), -std::cos(phi), 0.0);  // from V toward the root
  ExtractionOptions opt;
  opt.n_points = 40;
  const LiftingLine line = extract_lifting_line(c, opt);
  double off = 0, dir = 0, taper = 0;
  const double ratio = line.points[0].chord / (line.points[0].position - v).norm();
  for (const LinePoint& p : line.points) {
    const Vec3 r = p.position - v;
    off = std::max(off, (r - r.dot(w_ray) * w_ray).norm());
    dir = std::max(dir, (p.line_dir + w_ray).norm());
    if (p.chord > 0) taper = std::max(taper, std::abs(p.chord / r.norm() - ratio));
  }
  std::printf(
      "triangle: max distance from the analytic ray %.2e m, line_dir error %.2e, chord/r "
      "spread %.2e\n",
      off, dir, taper);
  // The solver's tolerance 1e-10 on |c.t| puts the sections within 1e-10 rad of the exact ones:
  // positions within ~1e-10 x 0.6 m, directions within 1e-10; 1e-9 leaves room for round-off.
  EXPECT_LE(off, 1e-9);
  EXPECT_LE(dir, 1e-9);
  EXPECT_LE(taper, 1e-9);  // the chord is proportional to the distance from the tip
}

TEST(LiftingLine, UpVectorIsMinusZForFlatRightWing) {
  WingPose q;  // flap, pitch, twist, droop all zero: the wing lies in the plane Z = 0
  ExtractionOptions opt;
  const LiftingLine line = extract_lifting_line(build_wing_contour(make_wing(q).points), opt);
  for (const LinePoint& p : line.points) {
    // Chord and line both in Z = 0, so up = chord x line is exactly -Z (round-off).
    EXPECT_LT((p.up_dir - Vec3(0, 0, -1)).norm(), 1e-12);
    EXPECT_GT(p.line_dir.y(), 0.0);   // root -> tip along +Y
    EXPECT_LT(p.chord_dir.x(), 0.0);  // leading -> trailing edge along -X
  }
}

TEST(LiftingLine, TwistRotatesChordAboutLineNoseUpWhenPositive) {
  WingPose q;
  const WingContour c = build_wing_contour(make_wing(q).points);
  ExtractionOptions opt;
  const LiftingLine plain = extract_lifting_line(c, opt);
  const WingPoints wp = make_wing(q).points;
  // Forearm-like ramp: 0 at the shoulder, 0.2 rad at the wrist and beyond.
  opt.twist = linear_twist(wp.shoulder, wp.wrist, 0.0, 0.2);
  const LiftingLine twisted = extract_lifting_line(c, opt);
  ASSERT_EQ(plain.points.size(), twisted.points.size());
  const Vec3 e = (wp.wrist - wp.shoulder) / (wp.wrist - wp.shoulder).squaredNorm();
  for (std::size_t k = 0; k < plain.points.size(); ++k) {
    const LinePoint &p = plain.points[k], &t = twisted.points[k];
    const double expect = 0.2 * std::clamp((p.position - wp.shoulder).dot(e), 0.0, 1.0);
    // Round-off on unit vectors and O(0.1) m positions.
    EXPECT_NEAR(t.twist, expect, 1e-14);
    EXPECT_EQ(t.position, p.position);
    EXPECT_EQ(t.chord, p.chord);
    EXPECT_NEAR(std::acos(std::clamp(t.chord_dir.dot(p.chord_dir), -1.0, 1.0)), expect, 1e-7);
    EXPECT_NEAR(t.chord_dir.dot(t.line_dir), 0.0, 1e-10);
    EXPECT_NEAR(t.up_dir.dot(t.chord_dir), 0.0, 1e-14);
    if (expect > 0) {
      EXPECT_GT(t.chord_dir.z(), 0.0);  // trailing edge down: nose up
    }
  }
}

TEST(LiftingLine, LeftWingIsMirrorImageWithUpAlsoMinusZAndSameTwistSense) {
  WingPose q = testing::paper_gait_pose(5, 24);
  const WingPoints right = make_wing(q).points;
  auto mirror = [](const Vec3& x) { return Vec3(x.x(), -x.y(), x.z()); };
  WingPoints left = right;
  left.shoulder = mirror(right.shoulder);
  left.wrist = mirror(right.wrist);
  left.hand_tip = mirror(right.hand_tip);
  for (Vec3& t : left.feather_tips) t = mirror(t);
  ExtractionOptions opt;
  opt.twist = [](const Vec3&) { return 0.1; };
  const LiftingLine r = extract_lifting_line(build_wing_contour(right), opt);
  opt.side = WingSide::kLeft;
  const LiftingLine l = extract_lifting_line(build_wing_contour(left), opt);
  ASSERT_EQ(r.points.size(), l.points.size());
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    // Mirror images to the solver's tolerance (sections within ~1e-10 rad of each other).
    EXPECT_LT((l.points[k].position - mirror(r.points[k].position)).norm(), 1e-9);
    EXPECT_LT((l.points[k].chord_dir - mirror(r.points[k].chord_dir)).norm(), 1e-8);
    EXPECT_LT((l.points[k].up_dir - mirror(r.points[k].up_dir)).norm(), 1e-8);
  }
  // Flat wings at zero angles: up is -Z on both sides; positive twist puts the TE down on both.
  WingPose flat;
  WingPoints fr = make_wing(flat).points, fl = fr;
  fl.shoulder = mirror(fr.shoulder);
  fl.wrist = mirror(fr.wrist);
  fl.hand_tip = mirror(fr.hand_tip);
  for (Vec3& t : fl.feather_tips) t = mirror(t);
  const LiftingLine lf = extract_lifting_line(build_wing_contour(fl), opt);
  for (const LinePoint& p : lf.points) {
    EXPECT_LT(p.line_dir.y(), 0.0);
    EXPECT_LT(p.up_dir.z(), -0.99);   // -Z, tilted by the 0.1 rad twist
    EXPECT_GT(p.chord_dir.z(), 0.0);  // trailing edge down: nose up
  }
}

TEST(LiftingLine, FirstGuessIsNotOrthogonalButExtractionIs) {
  const WingContour c = build_wing_contour(make_wing(testing::paper_gait_pose(3, 24)).points);
  const LiftingLine guess = first_guess_line(c, uniform_distribution(40), 1.0);
  ExtractionOptions opt;
  const LiftingLine line = extract_lifting_line(c, opt);
  std::printf("first guess max |c.t| = %.3f, extracted %.2e in %d iterations\n", guess.max_residual,
              line.max_residual, line.iterations);
  EXPECT_GT(guess.max_residual, 0.1);  // the iteration has real work to do
  EXPECT_LE(line.max_residual, opt.tolerance);
}

TEST(LiftingLine, WarmStartFromPreviousStepGivesSameLineFaster) {
  // Two phases 1/240 of a period apart (a time step of ~1 ms at 4 Hz).
  const WingContour c0 = build_wing_contour(make_wing(testing::paper_gait_pose(30, 240)).points);
  const WingContour c1 = build_wing_contour(make_wing(testing::paper_gait_pose(31, 240)).points);
  ExtractionOptions opt;
  const LiftingLine prev = extract_lifting_line(c0, opt);
  const LiftingLine cold = extract_lifting_line(c1, opt);
  opt.n_points = 47;  // the point count may change between steps
  const LiftingLine cold47 = extract_lifting_line(c1, opt);
  opt.warm_start = &prev;
  const LiftingLine warm47 = extract_lifting_line(c1, opt);
  opt.n_points = 40;
  const LiftingLine warm = extract_lifting_line(c1, opt);
  std::printf("iterations: cold %d, warm %d (47 points: cold %d, warm %d)\n", cold.iterations,
              warm.iterations, cold47.iterations, warm47.iterations);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_LT(warm47.iterations, cold47.iterations);
  // Same solution: both converged to |c.t| <= 1e-10 from different starts; the sections then
  // agree to ~1e-10 x chord (0.3 m); 1e-9 m leaves a margin.
  for (std::size_t k = 0; k < cold.points.size(); ++k)
    EXPECT_LT((warm.points[k].position - cold.points[k].position).norm(), 1e-9);
  for (std::size_t k = 0; k < cold47.points.size(); ++k)
    EXPECT_LT((warm47.points[k].position - cold47.points[k].position).norm(), 1e-9);
}

TEST(LiftingLine, ReportsNonConvergence) {
  const WingContour c = build_wing_contour(make_wing(testing::paper_gait_pose(12, 24)).points);
  ExtractionOptions opt;
  opt.max_iterations = 1;
  opt.tolerance = 1e-15;
  EXPECT_THAT([&] { extract_lifting_line(c, opt); },
              ::testing::ThrowsMessage<RunError>(::testing::HasSubstr("no convergence")));
}

TEST(LiftingLine, RejectsBadDistribution) {
  const WingContour c = build_wing_contour(make_wing(WingPose{}).points);
  ExtractionOptions opt;
  opt.distribution = {0.0, 0.6, 0.4, 1.0};
  EXPECT_THROW(extract_lifting_line(c, opt), std::invalid_argument);
  opt.distribution = {0.0, 0.5};
  EXPECT_THROW(extract_lifting_line(c, opt), std::invalid_argument);
}

TEST(LineTangents, SecantOfCircleIsExactTangent) {
  // Points evenly spaced on a circle: by symmetry the secant centred on a point is parallel to
  // the circle's tangent there, whatever the baseline (exact up to round-off).
  std::vector<Vec3> p;
  for (int k = 0; k <= 40; ++k) {
    const double a = 0.02 * k;
    p.push_back(Vec3(std::cos(a), std::sin(a), 0.0));
  }
  for (double b : {0.0, 0.05, 0.3}) {
    const std::vector<Vec3> t = line_tangents(p, std::vector<double>(p.size(), b));
    // Away from the ends, where the baseline would be clamped.
    for (std::size_t k = 10; k + 10 < p.size(); ++k) {
      const double a = 0.02 * static_cast<double>(k);
      EXPECT_LT((t[k] - Vec3(-std::sin(a), std::cos(a), 0.0)).norm(), 1e-12) << "k " << k;
    }
  }
}

}  // namespace
}  // namespace flapsim::geometry
