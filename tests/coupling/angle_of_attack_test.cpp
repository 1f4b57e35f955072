// Sign conventions of the coupled wing and the quasi-steady angle of attack (docs/coupling.md,
// "The figure-6 gait at 15 m/s: angle of attack and power"). On the real ibis, kinematics only (no
// flow): the lifting lines of two poses dt apart, their finite-difference velocities, and the
// angle of attack the lifting line would see without induced velocity,
//   alpha_qs = atan2(v_perp . e_up, v_perp . e_chord),  v_perp = (u_inf - v) minus its e_line part
// (liftingline/solve.cpp measures alpha the same way), and the geometric incidence alpha_geo
// (u_inf alone).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flapsim/coupling/wing_geometry.hpp"
#include "flapsim/multibody/kinematics.hpp"
#include "settled_bird.hpp"

namespace flapsim::coupling {
namespace {

namespace fb = flapsim::bird;

constexpr double kU0 = 15.0;  // m/s
constexpr double kT = 0.25;   // s, f = 4 Hz

using test::figure6;

double section_alpha(const liftingline::LinePoint& q, const Vec3& vrel) {
  const Vec3 vp = vrel - vrel.dot(q.e_line) * q.e_line;
  return std::atan2(vp.dot(q.e_up), vp.dot(q.e_chord));
}

/// The solver geometry of one wing at t (s), velocities by backward differences over dt (s),
/// with the feathers as settled at t = 0 (rigid with their bones: no flow here).
struct Pose {
  liftingline::LineGeometry g;
  liftingline::LineGeometry g_contour;  ///< velocities by geometry::contour_motion instead
  geometry::LiftingLine line;
  VecX q;
  Vec3 shoulder;
};

Pose pose(const fb::GaitParams& p, const fb::GaitRelations& rel, double t, double dt, int side,
          int n = 20) {
  test::SettledBird sb(p, rel, -1.0);  // gait valid from t = -1 s, as CoupledBird
  const fb::Bird& b = sb.b;
  const multibody::State& s = sb.s;
  const multibody::Data& d = sb.d;
  sb.at(t - dt);
  const auto prev = extract_wing_line(b, d, s.q, side, n, nullptr);
  const auto prev_contour = geometry::build_wing_contour(wing_points(b, d, side));
  sb.at(t);
  Pose r;
  r.line = extract_wing_line(b, d, s.q, side, n, &prev);
  r.g = to_line_geometry(r.line, geometry::finite_difference_motion(prev, r.line, dt), side);
  r.g_contour = to_line_geometry(r.line, geometry::contour_motion(prev_contour, r.line, dt), side);
  r.q = s.q;
  r.shoulder = fb::shoulder_position(b, d, side);
  return r;
}

// At mid-downstroke (t = 0) every joint of the figure-6 gait is at an extremum except the
// flapping q_sX (rate A_sX omega = 26.3 rad/s), so the wing turns rigidly about the shoulder's
// X axis (the body X axis pitched by q_sY = 3 deg): v = q_sX' a x (x - x_shoulder). Backward
// differences over T/750 (the wing turns 0.5 deg; the other joints move by O(dt^2)): alpha_qs
// from them matches the one from the exact v to 0.3 deg (the root point is not a material
// point: its section slides along the root closure). And the downstroke must raise the angle
// of attack (the air comes from below), the more the further out.
// (Over the run's step T/75 the line at t = -dt is the extraction's fallback, ~1 cm off the
// converged line, which adds ~3 m/s of spurious spanwise velocity: docs/coupling.md.)
TEST(AngleOfAttack, DownstrokeRaisesItByTheFlappingVelocity) {
  const fb::GaitParams p = figure6();
  for (int side = 0; side < 2; ++side) {
    const Pose P = pose(p, {}, 0.0, kT / 750, side);
    const double qsY = p.q0_sY - p.A_sY;  // sin(-pi/2) at t = 0
    const Vec3 axis(std::cos(qsY), 0, -std::sin(qsY));
    const double rate = p.A_sX * 2 * kPi * p.f * (side == 0 ? 1.0 : -1.0);  // left: mirrored
    const Vec3 u_inf(-kU0, 0, 0);
    double prev_gain = -1;
    const std::size_t n = P.g.size();
    for (std::size_t k = 0; k < n; ++k) {
      const auto& q = P.g[solver_index(k, n, side)];  // root to tip
      const Vec3 v_exact = rate * axis.cross(q.x - P.shoulder);
      const double a_fd = section_alpha(q, u_inf - q.v), a_ex = section_alpha(q, u_inf - v_exact);
      if (k > 0) {
        EXPECT_NEAR(a_fd * kRadToDeg, a_ex * kRadToDeg, 0.3) << "side " << side << " k " << k;
      }
      // The contour's motion is the wing's, at the root too (the root closure's trailing root
      // point turns with the arm about the shoulder's axis like the rest).
      const auto& qc = P.g_contour[solver_index(k, n, side)];
      EXPECT_NEAR(section_alpha(qc, u_inf - qc.v) * kRadToDeg, a_ex * kRadToDeg, 0.3)
          << "contour_motion, side " << side << " k " << k;
      EXPECT_GT(q.v.z(), -1e-9) << "the wing moves down (+Z) at mid-downstroke";
      const double gain = a_fd - section_alpha(q, u_inf);
      if (k > 0 && q.chord > 0) {
        EXPECT_GT(gain, prev_gain) << "k " << k;
      }
      prev_gain = gain;
    }
    // Near the tip the flapping speed (26.3 rad/s x ~0.6 m) is comparable to U0: the
    // quasi-steady angle of attack there is far beyond the polar's 16 deg (measured ~40 deg).
    const auto& tip = P.g[solver_index(n - 2, n, side)];
    EXPECT_GT(section_alpha(tip, u_inf - tip.v) * kRadToDeg, 30.0);
  }
}

// "Follow flow" (paper section 4.1, table 1): phi_wY = -pi/2 makes q_wY negative in the
// downstroke, twisting the wing nose-down there (and phi_sY does the same for the whole wing).
// With the figure-6 gait against the same gait without wrist rotation (A_wY = 0), at t = 0
// (q_wY = -0.083 A_sX = -4.98 deg): every section outboard of the elbow must be lower in
// incidence (nose down), the arm's nearly unchanged (0.5 deg: the trailing edge is a polyline
// through the feather tips, so s1's rest angle q_wY/2 reaches the arm's sections; measured
// -0.46 deg), and the outer hand (u > 0.8, whose sections end on the primaries, which turn
// rigidly with the hand) lower by q_wY to 1 deg (measured 0.67 deg at u = 0.84, whose trailing
// edge still lies partly between p1 and s1). In the upstroke (t = T/2,
// q_wY = +4.98 deg) the outer hand's incidence is higher. Measured profile, docs/coupling.md:
// forearm d = twist + up to -2 deg (s1's rest angle q_wY/2 moves the trailing edge too), so
// -6.6 deg at the wrist, then -2.4 deg just outboard of it (those sections end on s1/p1) rising
// to -5 deg at the tip: the incidence is not continuous at the wrist (a known limitation).
TEST(AngleOfAttack, WristRotationFollowsTheFlow) {
  const fb::GaitParams p = figure6();
  fb::GaitRelations none;
  none.A_wY_per_A_sX = 0.0;
  const double qwy = -0.083 * p.A_sX;  // at t = 0
  const double dt = kT / 750;          // both poses' extractions converge (see above)
  for (int side = 0; side < 2; ++side) {
    const Pose A = pose(p, {}, 0.0, dt, side), B = pose(p, none, 0.0, dt, side);
    const fb::Bird b = fb::build_bird(fb::BirdSpec{});
    EXPECT_NEAR(A.q[b.wing[side].coord[fb::kWristY]], qwy, 1e-12);
    const std::size_t n = A.g.size();
    ASSERT_EQ(B.g.size(), n);
    const Vec3 u_inf(-kU0, 0, 0);
    int outer = 0, arm = 0;
    bool forearm_seen = false;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const auto& a = A.g[solver_index(k, n, side)];
      const auto& c = B.g[solver_index(k, n, side)];
      const double d = (section_alpha(a, u_inf) - section_alpha(c, u_inf)) * kRadToDeg;
      const double tw = A.line.points[k].twist;  // forearm twist applied (0 off the forearm)
      if (tw != 0.0) forearm_seen = true;
      if (!forearm_seen) {  // the arm, inboard of the elbow
        EXPECT_NEAR(d, 0.0, 0.5) << "side " << side << " k " << k;
        ++arm;
        continue;
      }
      EXPECT_LT(tw, 1e-15) << "twist nose down in the downstroke, k " << k;
      EXPECT_LT(d, -0.1) << "side " << side << " k " << k;
      if (A.line.points[k].u > 0.8) {
        EXPECT_NEAR(d, qwy * kRadToDeg, 1.0) << "side " << side << " k " << k;
        ++outer;
      }
    }
    EXPECT_GE(outer, 2);
    EXPECT_GE(arm, 2);
    // Mid-upstroke: q_wY = +4.98 deg, the hand pitched nose up against the no-twist gait.
    const Pose U = pose(p, {}, kT / 2, dt, side), V = pose(p, none, kT / 2, dt, side);
    const auto& a = U.g[solver_index(n - 3, n, side)];
    const auto& c = V.g[solver_index(n - 3, n, side)];
    EXPECT_GT(section_alpha(a, u_inf), section_alpha(c, u_inf) + 2 * kDegToRad);
  }
}

// The shoulder's pitch q_sY turns the whole wing about the body's Y axis: at mid-downstroke
// (wing spread flat, unswept) 2 deg more q0_sY gives 2 deg more incidence outboard of the root
// closure (whose chord runs along the body axis by construction, geometry/wing_contour.hpp).
// Tolerance 0.5 deg: the root closure does not turn with the wing, so the sections at a given
// index slide slightly along the span, and along the forearm the incidence varies by the
// twist's ~1.3 deg per point (measured: 2.0-2.1 deg on the arm and hand, up to 2.33 deg on the
// forearm and at the tip).
TEST(AngleOfAttack, ShoulderPitchIsNoseUpPositive) {
  fb::GaitParams p = figure6(), q = figure6();
  q.q0_sY += 2 * kDegToRad;
  const Vec3 u_inf(-kU0, 0, 0);
  for (int side = 0; side < 2; ++side) {
    const Pose A = pose(p, {}, 0.0, kT / 75, side), B = pose(q, {}, 0.0, kT / 75, side);
    const std::size_t n = A.g.size();
    for (std::size_t k = 3; k + 1 < n; ++k) {
      const auto& a = A.g[solver_index(k, n, side)];
      const auto& b = B.g[solver_index(k, n, side)];
      EXPECT_NEAR((section_alpha(b, u_inf) - section_alpha(a, u_inf)) * kRadToDeg, 2.0, 0.5)
          << "side " << side << " k " << k;
      // chord from leading to trailing edge (about -X), up about -Z (frame I, Z down).
      EXPECT_LT(a.e_chord.x(), -0.9);
      EXPECT_LT(a.e_up.z(), -0.9);
    }
  }
}

}  // namespace
}  // namespace flapsim::coupling
