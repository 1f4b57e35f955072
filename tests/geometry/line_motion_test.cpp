#include "flapsim/geometry/line_motion.hpp"

#include <gtest/gtest.h>

#include "synthetic_wing.hpp"

namespace flapsim::geometry {
namespace {

using testing::make_wing;
using testing::paper_gait_pose;

WingPoints transformed(const WingPoints& w, const Mat3& r, const Vec3& o, const Vec3& shift) {
  auto f = [&](const Vec3& x) -> Vec3 { return o + r * (x - o) + shift; };
  WingPoints out = w;
  out.shoulder = f(w.shoulder);
  out.wrist = f(w.wrist);
  out.hand_tip = f(w.hand_tip);
  out.body_forward = r * w.body_forward;
  for (Vec3& t : out.feather_tips) t = f(t);
  return out;
}

constexpr double kDt = 1e-3;  // s

TEST(LineMotion, TranslatedLineGivesExactVelocity) {
  ExtractionOptions opt;
  const LiftingLine a =
      extract_lifting_line(build_wing_contour(make_wing(paper_gait_pose(5, 24)).points), opt);
  LiftingLine b = a;
  const Vec3 v(-15.0, 0.3, 2.0);
  for (LinePoint& p : b.points) p.position += v * kDt;
  for (const PointMotion& m : finite_difference_motion(a, b, kDt)) {
    // (x + v dt - x)/dt: round-off of O(0.3) m positions over dt, ~1e-16 * 0.3 / 1e-3 ~ 1e-13.
    EXPECT_LT((m.velocity - v).norm(), 1e-10);
    EXPECT_LT(m.angular_velocity.norm(), 1e-12);
  }
}

TEST(LineMotion, RigidTranslationOfWingGivesExactVelocity) {
  const WingPoints w = make_wing(paper_gait_pose(7, 24)).points;
  const Vec3 v(-15.0, 0.5, -3.0);
  ExtractionOptions opt;
  const LiftingLine a = extract_lifting_line(build_wing_contour(w), opt);
  const LiftingLine b = extract_lifting_line(
      build_wing_contour(transformed(w, Mat3::Identity(), Vec3::Zero(), v * kDt)), opt);
  double err = 0;
  for (const PointMotion& m : finite_difference_motion(a, b, kDt))
    err = std::max(err, (m.velocity - v).norm());
  std::printf("rigid translation, re-extracted: max velocity error %.2e m/s\n", err);
  // Both extractions converge to |c.t| <= 1e-10, so their sections agree to ~1e-10 x 0.3 m;
  // over dt = 1e-3 s that is 3e-8 m/s; 1e-6 m/s leaves room for the solver path.
  EXPECT_LT(err, 1e-6);
}

TEST(LineMotion, RigidRotationGivesExactAngularVelocity) {
  const WingPoints w = make_wing(paper_gait_pose(2, 24)).points;
  const Vec3 axis = Vec3(0.9, 0.1, -0.3).normalized();
  const double angle = 0.01;  // rad over dt: 10 rad/s
  const Mat3 r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  const Vec3 o = w.shoulder;
  ExtractionOptions opt;
  const LiftingLine a = extract_lifting_line(build_wing_contour(w), opt);
  const LiftingLine b =
      extract_lifting_line(build_wing_contour(transformed(w, r, o, Vec3::Zero())), opt);
  const auto m = finite_difference_motion(a, b, kDt);
  double werr = 0, verr = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    werr = std::max(werr, (m[k].angular_velocity - angle / kDt * axis).norm());
    // First-order differences give the chord of the arc: ((R - I)(x - o))/dt exactly.
    verr = std::max(
        verr, (m[k].velocity - (r - Mat3::Identity()) * (a.points[k].position - o) / kDt).norm());
  }
  std::printf(
      "rigid rotation, re-extracted: angular velocity error %.2e rad/s, velocity %.2e m/s\n", werr,
      verr);
  // Section frames agree to ~1e-10 rad between the two extractions: 1e-7 rad/s over dt; 1e-5
  // leaves room for the tangent of the tip point (taken from its neighbour) and the solver path.
  EXPECT_LT(werr, 1e-5);
  EXPECT_LT(verr, 1e-6);
}

TEST(LineMotion, ChangingPointCountMatchesByDistributionParameter) {
  // Triangle wing (straight line, analytic in lifting_line_test): the line is straight and its
  // points are linear in u, so linear interpolation in u of the previous line is exact and a
  // rigid translation gives the exact velocity even when the point count changes.
  const double c0 = 0.3, span = 0.6;
  WingPoints w;
  w.shoulder = Vec3(0, 0, 0);
  const Vec3 v_tip(-c0, span, 0);
  w.wrist = 0.45 * v_tip;
  w.hand_tip = 0.6 * v_tip;
  w.body_forward = Vec3::UnitX();
  for (double f : {0.1, 0.3, 0.5, 0.7, 0.9, 1.0}) w.feather_tips.push_back(Vec3(-c0, f * span, 0));
  const Vec3 v(-15.0, 0.0, 1.0);
  ExtractionOptions opt;
  opt.n_points = 40;
  const LiftingLine a = extract_lifting_line(build_wing_contour(w), opt);
  opt.n_points = 57;
  const LiftingLine b = extract_lifting_line(
      build_wing_contour(transformed(w, Mat3::Identity(), Vec3::Zero(), v * kDt)), opt);
  const auto m = finite_difference_motion(a, b, kDt);
  ASSERT_EQ(m.size(), 57u);
  for (const PointMotion& p : m) {
    EXPECT_LT((p.velocity - v).norm(), 1e-6);  // as in RigidTranslationOfWingGivesExactVelocity
    EXPECT_LT(p.angular_velocity.norm(), 1e-6);
  }
}

TEST(LineMotion, RejectsNonPositiveTimeStep) {
  ExtractionOptions opt;
  const LiftingLine a =
      extract_lifting_line(build_wing_contour(make_wing(paper_gait_pose(0, 24)).points), opt);
  EXPECT_THROW(finite_difference_motion(a, a, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace flapsim::geometry
