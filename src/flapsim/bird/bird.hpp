// bird: the bird's body as a multibody tree (paper section 2.1, appendix A; docs/bird.md).
//
// Tree (frames in this order):
//   body:  Tx, Ty, Tz (inertial axes), then Rz (yaw), Ry (pitch), Rx (roll) = frame "body"
//          (1.1 kg ellipsoid). Each of the six coordinates is Free, Locked or Prescribed.
//   wing (right, then left):  shoulder Ry, Rx, Rz = "arm"; elbow Rz = "forearm"; wrist Ry,
//          Rz = "hand" (cylinders). Coordinates Prescribed by the gait (or Locked / Free).
//   feathers (optional): on each wing p3 is a Fixed frame on the hand tip; every other feather
//          hangs on its bone through a spreading Rz (damper C_spread) and then a camber Ry
//          (spring K_camber, damper C_camber; s1's rest angle = ½ q_wY), both massless first
//          order. The feather's shaft is its frame's −X axis (right wing), tip at distance l.
//   tendons: point springs between neighbouring feather tips (rest 0) and s4–s4 across.
// Left wing: mirror image through XZ. Its shoulder joint frame is turned by π about Y, so every
// joint axis is mirrored and a symmetric gait gives the left wing the SAME coordinates as the
// right; inside that turned frame all positions are those of the right wing negated.
#pragma once

#include <array>
#include <string>

#include "flapsim/bird/anatomy.hpp"
#include "flapsim/bird/gait.hpp"
#include "flapsim/multibody/integrator.hpp"
#include "flapsim/multibody/model.hpp"

namespace flapsim::bird {

/// Body coordinates in tree order: x, y, z (m, frame I), yaw, pitch, roll (rad).
enum BodyCoord { kBodyX = 0, kBodyY, kBodyZ, kBodyYaw, kBodyPitch, kBodyRoll };
const char* body_coord_name(int i);  ///< "x", "y", "z", "yaw", "pitch", "roll"

struct BirdSpec {
  AnatomySpec anatomy = AnatomySpec::ibis();
  /// Roles of the body coordinates (Free, Locked or Prescribed) and their lock values (m, rad).
  std::array<multibody::Role, 6> body_role{multibody::Role::Locked, multibody::Role::Locked,
                                           multibody::Role::Locked, multibody::Role::Locked,
                                           multibody::Role::Locked, multibody::Role::Locked};
  std::array<double, 6> body_lock{};
  multibody::Role wing_role = multibody::Role::Prescribed;  ///< all 12 wing joints
  bool feathers = true;            ///< false: the rigid 18-coordinate skeleton
  Vec3 gravity_I{0.0, 0.0, 9.81};  ///< m/s², frame I
};

struct FeatherIndex {
  int frame = -1;         ///< frame of the feather (shaft along ∓X, tip at tip_frame)
  int spread_coord = -1;  ///< -1 for p3 (rigid)
  int camber_coord = -1;
  int bone_frame = -1;             ///< frame of the bone it is attached to
  Vec3 root_frame = Vec3::Zero();  ///< root point in the feather frame (origin), m
  Vec3 tip_frame = Vec3::Zero();   ///< tip point in the feather frame, m
};

struct WingIndex {
  std::array<int, kWingJoints> coord{};   ///< sY, sX, sZ, eZ, wY, wZ
  int arm = -1, forearm = -1, hand = -1;  ///< frames
  double sign_y = 1.0;  ///< +1 right, −1 left: bone axis is sign_y·Y in the bone frames
  std::array<FeatherIndex, kFeathers> feather;
};

struct Bird {
  multibody::Model model;
  AnatomySpec anatomy;
  std::array<int, 6> body_coord{};
  int body = -1;                  ///< frame of the body
  std::array<WingIndex, 2> wing;  ///< [0] right, [1] left
  bool feathers = false;
  int rigid_coords() const { return 18; }
};

/// Builds the tree. Throws InputError for an invalid anatomy or a body role that is not
/// Free/Locked/Prescribed.
Bird build_bird(const BirdSpec& spec);

/// Writes one wing's gait angles (rad), rates and accelerations into full (nq) vectors.
void set_wing_motion(const Bird& b, int side, const WingMotion& w, VecX& q, VecX& qd, VecX& qdd);
/// Prescribed motion of both wings from their gaits (captures references: keep them alive).
/// Prescribed body coordinates are left untouched (hold their current values).
multibody::PrescribedMotion gait_motion(const Bird& b, const Gait& right, const Gait& left);

/// Relaxes the massless feather coordinates of s to their tendon/spring equilibrium with the
/// skeleton frozen at s.q (rates zero): first-order flow to |q̇_m| < tol (rad/s) or max_iter.
/// Returns the final max |q̇_m| (rad/s).
double settle_feathers(const Bird& b, multibody::State& s, double tol = 1e-9, int max_iter = 20000);

/// Positions in I (m) of named wing points, after multibody::forward_kinematics.
Vec3 shoulder_position(const Bird& b, const multibody::Data& d, int side);
Vec3 elbow_position(const Bird& b, const multibody::Data& d, int side);
Vec3 wrist_position(const Bird& b, const multibody::Data& d, int side);
Vec3 hand_tip_position(const Bird& b, const multibody::Data& d, int side);
Vec3 feather_root(const Bird& b, const multibody::Data& d, int side, int feather);
Vec3 feather_tip(const Bird& b, const multibody::Data& d, int side, int feather);
/// Wingtip = tip of p3 (with feathers) or the hand tip (rigid skeleton).
Vec3 wingtip_position(const Bird& b, const multibody::Data& d, int side);

/// Pronation twist (rad) at distance xi (m) from the elbow along the forearm of one wing.
double forearm_twist(const Bird& b, const VecX& q, int side, double xi);

}  // namespace flapsim::bird
