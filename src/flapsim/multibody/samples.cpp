// multibody: sample models built in code (see samples.hpp).
#include "flapsim/multibody/samples.hpp"

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace flapsim::multibody::samples {

/// Inertia about the CoM of a solid cylinder of mass m, radius r, length l along local axis k.
Mat3 cylinder_inertia(double m, double r, double l, int k) {
  Mat3 I = Mat3::Identity() * (m * (3 * r * r + l * l) / 12.0);
  I(k, k) = 0.5 * m * r * r;
  return I;
}

/// Inertia about the centre of a solid ellipsoid of mass m and semi-axes a, b, c (X, Y, Z).
Mat3 ellipsoid_inertia(double m, double a, double b, double c) {
  return Vec3(m * (b * b + c * c) / 5, m * (a * a + c * c) / 5, m * (a * a + b * b) / 5)
      .asDiagonal();
}

/// Rotation of angle a (rad) about unit axis u.
Mat3 rot(const Vec3& u, double a) { return Eigen::AngleAxisd(a, u.normalized()).matrix(); }

/// A random tree of `n` frames: random joint types (two thirds rotations), random placements,
/// massless intermediate frames (every third frame that has children), random positive
/// inertias on the others (so every subtree carries inertia). All coordinates Free; gravity on;
/// random joint springs and dampers when with_springs.
Model random_tree(unsigned seed, int n, bool with_springs) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_int_distribution<int> type(0, 8);
  std::vector<int> parent(n, -1);
  std::vector<bool> has_child(n, false);
  for (int i = 1; i < n; ++i) {
    parent[i] = std::uniform_int_distribution<int>(-1, i - 1)(gen);
    if (parent[i] >= 0) has_child[parent[i]] = true;
  }
  ModelBuilder b;
  for (int i = 0; i < n; ++i) {
    const int t = type(gen);
    const JointType jt = t < 6 ? JointType(t % 3) : JointType(t - 3);
    const Vec3 p(0.3 * U(gen), 0.3 * U(gen), 0.3 * U(gen));
    const Mat3 R = rot(Vec3(U(gen), U(gen), U(gen)), 2.0 * U(gen));
    const int f = b.add_frame(std::string("f").append(std::to_string(i)), parent[i], jt, p, R);
    if (!(has_child[i] && i % 3 == 1)) {
      const double m = 0.5 + 0.5 * (U(gen) + 1.0);
      const Mat3 A = rot(Vec3(U(gen), U(gen), U(gen)), 3.0 * U(gen));
      const Vec3 d(0.01 + 0.02 * (U(gen) + 1), 0.01 + 0.02 * (U(gen) + 1),
                   0.005 + 0.01 * (U(gen) + 1));
      b.set_body(f, m, Vec3(0.2 * U(gen), 0.2 * U(gen), 0.2 * U(gen)),
                 A * Mat3(d.asDiagonal()) * A.transpose());
    }
    if (with_springs)
      b.set_joint_spring(b.coord_of(f), 2.0 + U(gen), 0.1 + 0.05 * U(gen), 0.1 * U(gen));
  }
  return b.build();
}

/// The 18-coordinate two-arm tree: base 1.1 kg ellipsoid (semi-axes 0.15, 0.06, 0.06 m) on
/// Tx Ty Tz Rz Ry Rx; each arm: shoulder Ry Rx Rz, elbow Rz, wrist Ry Rz, segments as cylinders
/// along the local span axis (lengths 0.134, 0.162, 0.084 m, masses 0.02, 0.02, 0.01 kg, radius
/// 8 mm); right arm along +Y, left along −Y. Base coordinates Free; arm coordinates Free when
/// arms_free, else Prescribed. With vanes_per_arm > 0, massless vanes (two first-order
/// rotations each, Rx with K = 8, C = 0.04 and Rz with C = 0.04) hang along the arm, their tips
/// linked by point springs (100 N/m) and the two innermost across (500 N/m, L0 = 0.05 m).
TwoArmTree two_arm_tree(bool arms_free, int vanes_per_arm, bool gravity) {
  TwoArmTree t;
  ModelBuilder b;
  int f = b.add_frame("tx", -1, JointType::Tx);
  f = b.add_frame("ty", f, JointType::Ty);
  f = b.add_frame("tz", f, JointType::Tz);
  f = b.add_frame("rz", f, JointType::Rz);
  f = b.add_frame("ry", f, JointType::Ry);
  f = b.add_frame("base", f, JointType::Rx);
  b.set_body(f, 1.1, Vec3::Zero(), ellipsoid_inertia(1.1, 0.15, 0.06, 0.06));
  t.base = f;
  const double len[3] = {0.134, 0.162, 0.084}, mass[3] = {0.02, 0.02, 0.01}, r = 0.008;
  std::vector<std::pair<int, Vec3>> roots[2];  // vane roots (frame, point)
  for (int s = 0; s < 2; ++s) {
    const double y = s == 0 ? 1.0 : -1.0;
    const std::string side = s == 0 ? "r_" : "l_";
    int g = b.add_frame(side + "sY", t.base, JointType::Ry, Vec3(0.02, 0.05 * y, -0.02));
    g = b.add_frame(side + "sX", g, JointType::Rx);
    t.arm[s] = b.add_frame(side + "arm", g, JointType::Rz);
    t.forearm[s] = b.add_frame(side + "forearm", t.arm[s], JointType::Rz, Vec3(0, len[0] * y, 0));
    g = b.add_frame(side + "wY", t.forearm[s], JointType::Ry, Vec3(0, len[1] * y, 0));
    t.hand[s] = b.add_frame(side + "hand", g, JointType::Rz);
    const int seg[3] = {t.arm[s], t.forearm[s], t.hand[s]};
    for (int k = 0; k < 3; ++k)
      b.set_body(seg[k], mass[k], Vec3(0, 0.5 * len[k] * y, 0),
                 cylinder_inertia(mass[k], r, len[k], 1));
    for (int k = 0; k < vanes_per_arm; ++k) {
      const double u = (k + 0.5) / vanes_per_arm;  // 0 tip .. 1 root, along the arm
      const double L = len[0] + len[1] + len[2];
      double sp = (1.0 - u) * L;  // span position from the shoulder
      int seg_i = sp > len[0] + len[1] ? 2 : sp > len[0] ? 1 : 0;
      const double off = seg_i == 2 ? len[0] + len[1] : seg_i == 1 ? len[0] : 0.0;
      roots[s].push_back({seg[seg_i], Vec3(0, (sp - off) * y, 0)});
    }
  }
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "r_" : "l_";
    int prev = -1;
    for (int k = 0; k < vanes_per_arm; ++k) {
      const auto& [seg, p] = roots[s][k];
      const int a = b.add_frame(side + "vane" + std::to_string(k) + "_x", seg, JointType::Rx, p);
      const int c = b.add_frame(side + "vane" + std::to_string(k), a, JointType::Rz);
      b.set_joint_spring(b.coord_of(a), 8.0, 0.04, 0.0);
      b.set_joint_spring(b.coord_of(c), 0.0, 0.04, 0.0);
      b.set_role(b.coord_of(a), Role::MasslessFirstOrder);
      b.set_role(b.coord_of(c), Role::MasslessFirstOrder);
      t.vane_frames.push_back(c);
      if (prev >= 0)
        b.add_point_spring(side + "link" + std::to_string(k), prev, t.vane_tip, c, t.vane_tip,
                           100.0, 0.0);
      prev = c;
    }
  }
  if (vanes_per_arm > 0)
    b.add_point_spring("cross", t.vane_frames[vanes_per_arm - 1], t.vane_tip,
                       t.vane_frames[2 * vanes_per_arm - 1], t.vane_tip, 500.0, 0.05);
  if (!gravity) b.set_gravity(Vec3::Zero());
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "r_" : "l_";
    // Model is not built yet: look the coordinates up through the builder's frame order.
    t.sY[s] = 6 + 6 * s + 0;
    t.sX[s] = 6 + 6 * s + 1;
    t.sZ[s] = 6 + 6 * s + 2;
    t.eZ[s] = 6 + 6 * s + 3;
    t.wY[s] = 6 + 6 * s + 4;
    t.wZ[s] = 6 + 6 * s + 5;
    if (!arms_free)
      for (int c = 6 + 6 * s; c < 12 + 6 * s; ++c) b.set_role(c, Role::Prescribed);
  }
  t.model = b.build();
  return t;
}

/// A smooth periodic motion of the arm coordinates of a two-arm tree: q = q0 + A sin(ω t + φ)
/// per coordinate, the same on both arms (mirror-symmetric in Y when `mirror`); amplitude
/// about sX with mean `sx0` (rad).
PrescribedMotion arm_motion(const TwoArmTree& t, double sx0, double amp, double freq) {
  const double w = 2.0 * kPi * freq;
  return [&t, sx0, amp, w](double time, VecX& q, VecX& qd, VecX& qdd) {
    const double q0[6] = {0.1, sx0, 0.2, -0.5, 0.05, 0.5};
    const double A[6] = {0.05, amp, 0.5 * amp, 0.4 * amp, 0.08 * amp, 0.4 * amp};
    const double ph[6] = {-kPi / 2, 0.0, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2};
    for (int s = 0; s < 2; ++s) {
      const double sign[6] = {1, s == 0 ? 1.0 : -1.0, s == 0 ? 1.0 : -1.0, s == 0 ? 1.0 : -1.0,
                              1, s == 0 ? 1.0 : -1.0};
      const int c0[6] = {t.sY[s], t.sX[s], t.sZ[s], t.eZ[s], t.wY[s], t.wZ[s]};
      for (int k = 0; k < 6; ++k) {
        const double a = w * time + ph[k];
        q[c0[k]] = sign[k] * (q0[k] + A[k] * std::sin(a));
        qd[c0[k]] = sign[k] * A[k] * w * std::cos(a);
        qdd[c0[k]] = -sign[k] * A[k] * w * w * std::sin(a);
      }
    }
  };
}

// A passive 3D tree: a rod on Ry, a second rod on Rx at its tip, a slider (Tz) on the first rod,
// joint springs, gravity, a point spring from the second rod to a fixed anchor. No damping.
Model passive_tree() {
  ModelBuilder b;
  const int l1 = b.add_frame("rod1", -1, JointType::Ry);
  b.set_body(l1, 1.0, Vec3(0, 0, 0.5), cylinder_inertia(1.0, 0.05, 1.0, 2));
  b.set_joint_spring(0, 3.0, 0.0, 0.2);
  const int l2 = b.add_frame("rod2", l1, JointType::Rx, Vec3(0, 0, 1.0));
  b.set_body(l2, 0.7, Vec3(0, 0, 0.4), cylinder_inertia(0.7, 0.04, 0.8, 2));
  b.set_joint_spring(1, 2.0, 0.0, 0.0);
  const int sl = b.add_frame("slider", l1, JointType::Tz, Vec3(0.1, 0, 0.5));
  b.set_body(sl, 0.3, Vec3(0.05, 0, 0), Mat3::Identity() * 1e-3);
  b.set_joint_spring(2, 50.0, 0.0, 0.0);
  const int anchor = b.add_frame("anchor", -1, JointType::Fixed, Vec3(0.5, 0.3, 0.2));
  b.add_point_spring("tendon", l2, Vec3(0, 0, 0.8), anchor, Vec3::Zero(), 5.0, 0.3);
  return b.build();
}

}  // namespace flapsim::multibody::samples
