// bird: building the multibody tree of the bird (see bird.hpp and docs/bird.md).
#include "flapsim/bird/bird.hpp"

#include <cmath>
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/multibody/dynamics.hpp"
#include "flapsim/multibody/kinematics.hpp"

namespace flapsim::bird {

namespace mb = flapsim::multibody;

const char* body_coord_name(int i) {
  static const char* names[6] = {"x", "y", "z", "yaw", "pitch", "roll"};
  FLAPSIM_CHECK(i >= 0 && i < 6, "body coordinate index out of range");
  return names[i];
}

namespace {

Mat3 rot_z(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

void build_wing(const AnatomySpec& a, const BirdSpec& spec, int side, int body,
                mb::ModelBuilder& mbld, WingIndex& w) {
  const double sy = side == 0 ? 1.0 : -1.0;  // positions inside the wing: right ones times sy
  const std::string pre = side == 0 ? "right." : "left.";
  w.sign_y = sy;
  // Shoulder joint frame: on the body at the shoulder; for the left wing turned by π about Y
  // (X → −X, Z → −Z), which mirrors the X and Z joint axes (docs/bird.md, "Tree and coordinates").
  const Vec3 shoulder(a.shoulder_B.x(), sy * a.shoulder_B.y(), a.shoulder_B.z());
  const Mat3 R0 = side == 0 ? Mat3::Identity() : Mat3(Vec3(-1.0, 1.0, -1.0).asDiagonal());
  const Vec3 along(0.0, sy, 0.0);  // bone axis, bone-frame components
  const int fsY = mbld.add_frame(pre + "sY", body, mb::JointType::Ry, shoulder, R0);
  const int fsX = mbld.add_frame(pre + "sX", fsY, mb::JointType::Rx);
  w.arm = mbld.add_frame(pre + "sZ", fsX, mb::JointType::Rz);
  w.forearm = mbld.add_frame(pre + "eZ", w.arm, mb::JointType::Rz, a.l_arm * along);
  const int fwY = mbld.add_frame(pre + "wY", w.forearm, mb::JointType::Ry, a.l_forearm * along);
  w.hand = mbld.add_frame(pre + "wZ", fwY, mb::JointType::Rz);
  const int frames[kWingJoints] = {fsY, fsX, w.arm, w.forearm, fwY, w.hand};
  for (int j = 0; j < kWingJoints; ++j) {
    w.coord[j] = mbld.coord_of(frames[j]);
    mbld.set_role(w.coord[j], spec.wing_role, 0.0);
  }
  const Bone bones[3] = {Bone::Arm, Bone::Forearm, Bone::Hand};
  const int bone_frames[3] = {w.arm, w.forearm, w.hand};
  for (int i = 0; i < 3; ++i)
    mbld.set_body(bone_frames[i], bone_mass(a, bones[i]), 0.5 * bone_length(a, bones[i]) * along,
                  bone_inertia(a, bones[i]));
  if (!spec.feathers) return;
  for (int i = 0; i < kFeathers; ++i) {
    const FeatherSpec& fs = a.feathers[i];
    FeatherIndex& fi = w.feather[i];
    fi.bone_frame = bone_frames[static_cast<int>(fs.bone)];
    const Vec3 root = fs.position * bone_length(a, fs.bone) * along;
    const std::string n = pre + feather_name(i);
    // Mirroring composed with the π turn about Y is the point inversion: the same rotations,
    // positions negated. So R = Rz(rest_spread) on both wings.
    if (i == kP3) {
      fi.frame =
          mbld.add_frame(n, fi.bone_frame, mb::JointType::Fixed, root, rot_z(fs.rest_spread));
    } else {
      const int fsp = mbld.add_frame(n + ".spread", fi.bone_frame, mb::JointType::Rz, root,
                                     rot_z(fs.rest_spread));
      fi.spread_coord = mbld.coord_of(fsp);
      fi.frame = mbld.add_frame(n + ".camber", fsp, mb::JointType::Ry);
      fi.camber_coord = mbld.coord_of(fi.frame);
      mbld.set_role(fi.spread_coord, mb::Role::MasslessFirstOrder);
      mbld.set_role(fi.camber_coord, mb::Role::MasslessFirstOrder);
      mbld.set_joint_spring(fi.spread_coord, 0.0, a.C_spread, 0.0);         // T_Y = −C_Y φ̇_Y
      mbld.set_joint_spring(fi.camber_coord, a.K_camber, a.C_camber, 0.0);  // T_X (app. A)
      if (i == kS1)  // φ_X,0,s1 = q_wY / 2 (appendix A)
        mbld.set_rest_coupling(fi.camber_coord, w.coord[kWristY], a.s1_rest_twist_gain);
    }
    fi.root_frame = Vec3::Zero();
    fi.tip_frame = Vec3(-sy * fs.length, 0.0, 0.0);
  }
  for (int i = 0; i + 1 < kFeathers; ++i)
    mbld.add_point_spring(pre + feather_name(i) + "-" + feather_name(i + 1), w.feather[i].frame,
                          w.feather[i].tip_frame, w.feather[i + 1].frame,
                          w.feather[i + 1].tip_frame, a.K_tendon[i], 0.0);
}

}  // namespace

Bird build_bird(const BirdSpec& spec) {
  validate(spec.anatomy);
  const AnatomySpec& a = spec.anatomy;
  Bird b;
  b.anatomy = a;
  b.feathers = spec.feathers;
  mb::ModelBuilder mbld;
  mbld.set_gravity(spec.gravity_I);
  const mb::JointType body_joints[6] = {mb::JointType::Tx, mb::JointType::Ty, mb::JointType::Tz,
                                        mb::JointType::Rz, mb::JointType::Ry, mb::JointType::Rx};
  int parent = -1;
  for (int i = 0; i < 6; ++i) {
    const std::string n = i == 5 ? "body" : std::string("body.") + body_coord_name(i);
    parent = mbld.add_frame(n, parent, body_joints[i]);
    b.body_coord[i] = mbld.coord_of(parent);
    const mb::Role r = spec.body_role[i];
    if (r == mb::Role::MasslessFirstOrder)
      throw InputError("bird", std::string("body coordinate ") + body_coord_name(i) +
                                   " must be free, locked or prescribed");
    mbld.set_role(b.body_coord[i], r, spec.body_lock[i]);
  }
  b.body = parent;
  mbld.set_body(b.body, a.body_mass, Vec3::Zero(), body_inertia(a));
  for (int side = 0; side < 2; ++side) build_wing(a, spec, side, b.body, mbld, b.wing[side]);
  if (spec.feathers)
    mbld.add_point_spring("s4-s4", b.wing[0].feather[kS4].frame, b.wing[0].feather[kS4].tip_frame,
                          b.wing[1].feather[kS4].frame, b.wing[1].feather[kS4].tip_frame, a.K_s4s4,
                          a.L0_s4s4);
  b.model = mbld.build();
  return b;
}

void set_wing_motion(const Bird& b, int side, const WingMotion& w, VecX& q, VecX& qd, VecX& qdd) {
  for (int j = 0; j < kWingJoints; ++j) {
    const int c = b.wing[side].coord[j];
    q[c] = w.q[j];
    qd[c] = w.qd[j];
    qdd[c] = w.qdd[j];
  }
}

mb::PrescribedMotion gait_motion(const Bird& b, const Gait& right, const Gait& left) {
  return [&b, &right, &left](double t, VecX& q, VecX& qd, VecX& qdd) {
    set_wing_motion(b, 0, right.motion(t), q, qd, qdd);
    set_wing_motion(b, 1, left.motion(t), q, qd, qdd);
  };
}

double settle_feathers(const Bird& b, mb::State& s, double tol, int max_iter) {
  const mb::Model& m = b.model;
  if (m.massless.empty()) return 0.0;
  mb::Data d(m);
  mb::Loads loads(m);
  mb::State frozen = s;
  frozen.qd.setZero();
  const VecX qdd = VecX::Zero(m.nq);
  // Explicit Euler on C q̇ = τ − K (q − q_rest): stable for h < 2 min(C / K_eff); the stiffest
  // feather mode (s4: K_camber + K_s4s4 l² ≈ 19 N·m/rad, C = 0.04) has C/K ≈ 2 ms.
  const double h = 5e-4;
  double rate = 0.0;
  for (int it = 0; it < max_iter; ++it) {
    mb::hybrid_dynamics(m, frozen, qdd, loads, d);
    rate = 0.0;
    for (int c : m.massless) rate = std::max(rate, std::abs(d.rate[c]));
    if (rate < tol) break;
    for (int c : m.massless) frozen.q[c] += h * d.rate[c];
  }
  for (int c : m.massless) {
    s.q[c] = frozen.q[c];
    s.qd[c] = 0.0;
  }
  return rate;
}

Vec3 shoulder_position(const Bird& b, const mb::Data& d, int side) {
  return d.p_I[b.wing[side].arm];
}
Vec3 elbow_position(const Bird& b, const mb::Data& d, int side) {
  return d.p_I[b.wing[side].forearm];
}
Vec3 wrist_position(const Bird& b, const mb::Data& d, int side) { return d.p_I[b.wing[side].hand]; }
Vec3 hand_tip_position(const Bird& b, const mb::Data& d, int side) {
  const WingIndex& w = b.wing[side];
  return mb::point_position(d, w.hand, Vec3(0.0, w.sign_y * b.anatomy.l_hand, 0.0));
}
Vec3 feather_root(const Bird& b, const mb::Data& d, int side, int feather) {
  FLAPSIM_CHECK(b.feathers, "feather_root: the model has no feathers");
  return d.p_I[b.wing[side].feather[feather].frame];
}
Vec3 feather_tip(const Bird& b, const mb::Data& d, int side, int feather) {
  FLAPSIM_CHECK(b.feathers, "feather_tip: the model has no feathers");
  const FeatherIndex& f = b.wing[side].feather[feather];
  return mb::point_position(d, f.frame, f.tip_frame);
}
Vec3 wingtip_position(const Bird& b, const mb::Data& d, int side) {
  return b.feathers ? feather_tip(b, d, side, kP3) : hand_tip_position(b, d, side);
}

double forearm_twist(const Bird& b, const VecX& q, int side, double xi) {
  return forearm_twist(b.anatomy, xi, q[b.wing[side].coord[kWristY]]);
}

}  // namespace flapsim::bird
