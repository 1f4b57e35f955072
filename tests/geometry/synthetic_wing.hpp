// Synthetic bird-like right wings for the geometry tests (not the bird module's anatomy).
//
// Bone and feather lengths of the ibis (paper table 4); arm, forearm and hand rotate in a plane
// (sweep, elbow fold, wrist fold), feathers fan between the secondaries' direction and the hand's,
// the forearm twist q_wY is spread along the forearm (feather at fraction f gets f q_wY about the
// forearm axis) and applied whole to the primaries, the hand droops about the wrist, and the
// whole wing flaps and pitches about the shoulder. Frame I: X forward, Y right, Z down.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "flapsim/core/types.hpp"
#include "flapsim/geometry/force_transfer.hpp"
#include "flapsim/geometry/wing_contour.hpp"

namespace flapsim::geometry::testing {

struct WingPose {
  double flap = 0.0;               // rad, about X at the shoulder (+ = right wing down)
  double pitch = 0.0;              // rad, about Y at the shoulder (+ = nose up)
  double sweep = 30 * kDegToRad;   // rad, arm direction from +Y toward -X
  double elbow = -50 * kDegToRad;  // rad, forearm relative to arm (- = forward)
  double wrist = 30 * kDegToRad;   // rad, hand relative to forearm (+ = backward)
  double twist = 0.0;              // rad, q_wY (+ = trailing edge down)
  double droop = 0.0;  // rad, hand and primaries rotated about X at the wrist (+ = down)
  double fan = 1.0;    // scales the secondaries' outward spread
};

struct SyntheticWing {
  WingPoints points;
  std::vector<FeatherSegment> feathers;  // s4, s3, s2, s1, p1, p2, p3
  Vec3 elbow;
};

inline Mat3 rot(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

inline SyntheticWing make_wing(const WingPose& q) {
  const double la = 0.134, lf = 0.162, lh = 0.084;
  const double lfe[7] = {0.15, 0.175, 0.2, 0.225, 0.25, 0.275, 0.25};  // s4..s1, p1..p3
  // Planar directions: angle theta from +Y toward -X.
  auto dir = [](double theta) { return Vec3(-std::sin(theta), std::cos(theta), 0.0); };
  const double th_a = q.sweep, th_f = th_a + q.elbow, th_h = th_f + q.wrist;
  const Vec3 s(0.0, 0.025, 0.0);
  const Vec3 e = s + la * dir(th_a);
  const Vec3 w = e + lf * dir(th_f);
  const Vec3 h = w + lh * dir(th_h);
  // Feather roots: secondaries along the forearm (s4 at the elbow), primaries along the hand.
  const double frac[7] = {0.0, 0.3, 0.6, 0.9, 0.1, 0.55, 1.0};
  // Feather directions (angle from +Y toward -X): secondaries point back and slightly out,
  // primaries fan toward the hand direction, p3 along the hand.
  const double back = 90 * kDegToRad;
  const double th_s[4] = {back - 0 * q.fan * kDegToRad, back - 6 * q.fan * kDegToRad,
                          back - 12 * q.fan * kDegToRad, back - 20 * q.fan * kDegToRad};
  SyntheticWing out;
  out.elbow = e;
  std::vector<Vec3> roots(7), tips(7);
  for (int i = 0; i < 7; ++i) {
    double th;
    Vec3 root;
    if (i < 4) {
      root = e + frac[i] * (w - e);
      th = th_s[i];
    } else {
      root = w + frac[i] * (h - w);
      const double mix = (i - 3) / 3.0;
      th = (1 - mix) * th_s[3] + mix * th_h;
    }
    Vec3 d = dir(th);
    // Twist: about the bone axis through the root (+ about the outward axis = tip down).
    if (i < 4)
      d = rot(w - e, frac[i] * q.twist) * d;
    else
      d = rot(h - w, q.twist) * d;
    roots[i] = root;
    tips[i] = root + lfe[i] * d;
  }
  // Droop of the hand about an X axis through the wrist.
  Vec3 hand_tip = h;
  const Mat3 rd = rot(Vec3::UnitX(), q.droop);
  hand_tip = w + rd * (h - w);
  for (int i = 4; i < 7; ++i) {
    roots[i] = w + rd * (roots[i] - w);
    tips[i] = w + rd * (tips[i] - w);
  }
  // Shoulder rotation: pitch about Y, then flap about X.
  const Mat3 r = rot(Vec3::UnitY(), q.pitch) * rot(Vec3::UnitX(), q.flap);
  auto place = [&](const Vec3& x) -> Vec3 { return s + r * (x - s); };
  out.points.shoulder = s;
  out.points.body_forward = Vec3::UnitX();
  out.points.wrist = place(w);
  out.points.hand_tip = place(hand_tip);
  out.elbow = place(e);
  for (int i = 0; i < 7; ++i) {
    out.points.feather_tips.push_back(place(tips[i]));
    out.feathers.push_back({place(roots[i]), place(tips[i])});
  }
  return out;
}

/// Poses over a synthetic flapping period (k of n): flap +-60 deg, folded in the upstroke.
inline WingPose period_pose(int k, int n) {
  const double phi = 2 * kPi * k / n;
  const double fold = 0.5 * (1 - std::cos(phi));  // 0 mid-downstroke... 1 in the upstroke
  WingPose q;
  q.flap = 60 * kDegToRad * std::sin(phi);
  q.pitch = 5 * kDegToRad;
  q.sweep = (30 + 5 * std::cos(phi)) * kDegToRad;
  q.elbow = (-50 - 20 * fold) * kDegToRad;
  q.wrist = (30 + 25 * fold) * kDegToRad;
  q.twist = 10 * kDegToRad * std::sin(phi);
  q.droop = 10 * kDegToRad * fold;
  q.fan = 1.0 - 0.5 * fold;
  return q;
}

/// Poses of the paper's gait (section 4.1 relations, figure 6 values: A_sX = 60 deg,
/// q0_sZ = 30 deg, q0_sY = 5 deg, A_sY = 2 deg), phase k/n of the period (k = 0: mid-downstroke,
/// fully extended; k = n/2: mid-upstroke, elbow -90 deg and the hand parallel to the arm).
inline WingPose paper_gait_pose(int k, int n) {
  const double phi = 2 * kPi * k / n;
  const double a = 60 * kDegToRad;
  WingPose q;
  q.flap = a * std::sin(phi);                                         // q_sX
  q.pitch = 5 * kDegToRad + 2 * kDegToRad * std::sin(phi - kPi / 2);  // q_sY
  q.sweep = 30 * kDegToRad + 0.5 * a * std::sin(phi - kPi / 2);       // q_sZ
  q.elbow = -0.75 * a + 0.75 * a * std::sin(phi + kPi / 2);           // q_eZ
  q.wrist = -q.elbow;                                                 // parallelism
  q.twist = 0.083 * a * std::sin(phi - kPi / 2);                      // q_wY
  q.droop = 0.0;
  q.fan = 1.0;
  return q;
}

/// Random poses in the ranges of period_pose and a little beyond (fixed seed).
inline std::vector<WingPose> random_poses(int n, unsigned seed = 12345) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  auto in = [&](double lo, double hi) { return (lo + (hi - lo) * uni(gen)) * kDegToRad; };
  std::vector<WingPose> poses;
  for (int i = 0; i < n; ++i) {
    WingPose q;
    q.flap = in(-70, 70);
    q.pitch = in(-10, 15);
    q.sweep = in(15, 40);
    q.elbow = in(-95, -40);
    q.wrist = in(15, 85);
    q.twist = in(-20, 20);
    q.droop = in(-10, 25);
    q.fan = 0.3 + 1.0 * uni(gen);
    poses.push_back(q);
  }
  return poses;
}

}  // namespace flapsim::geometry::testing
