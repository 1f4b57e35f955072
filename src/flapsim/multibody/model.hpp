// multibody: the constant description of a tree of rigid bodies in relative joint coordinates
// (paper section 2.1, the ROBOTRAN way; docs/multibody.md). Knows no fluid and no bird.
//
// The tree is a list of frames in topological order (a parent precedes its children). Each frame
// hangs on its parent through ONE elementary joint: rotation about, or translation along, the
// local X, Y or Z axis of a joint frame whose placement in the parent is fixed
// (R_parent_joint, p_parent_joint), or a Fixed weld. A physical joint with several degrees of
// freedom is a chain of frames; the intermediate frames carry no mass (e.g. shoulder: Ry frame,
// Rx frame, Rz frame = the arm). A frame with mass is a body: mass, centre of mass and inertia
// about the centre of mass, in the frame's own axes.
//
// Each non-Fixed frame owns one coordinate q_i (rad or m), numbered in frame order, with a role:
//   Free                 forward dynamics: q̈ solved from the equations of motion;
//   Prescribed           q, q̇, q̈ imposed as functions of time; the engine returns the
//                        generalised force (N·m or N) that imposes them;
//   Locked               prescribed constant q = lock_value, q̇ = q̈ = 0 (torque returned too);
//   MasslessFirstOrder   the coordinate of a massless subtree on a spring/damper joint:
//                        C q̇ = τ_applied − K (q − q_rest)  (its rate is a torque balance).
// Joint spring/damper of any coordinate: τ_joint = −K (q − q_rest,eff) − C q̇, with
// q_rest,eff = q_rest + rest_gain · q[rest_ref] (rest_ref = −1: no coupling; e.g. a rest angle
// that follows half of another joint's angle).
// Point-to-point springs (tendons): force K (L − L0) on each end point, towards the other one.
// Gravity: a constant acceleration vector in the inertial frame I (default (0, 0, +9.81) m/s²,
// Z down, core/frames.hpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "flapsim/core/types.hpp"

namespace flapsim::multibody {

enum class JointType { Rx, Ry, Rz, Tx, Ty, Tz, Fixed };
enum class Role { Free, Prescribed, Locked, MasslessFirstOrder };

bool is_rotation(JointType t);
/// The joint's local axis (unit X, Y or Z); zero for Fixed.
Vec3 joint_axis(JointType t);
const char* to_string(JointType t);
const char* to_string(Role r);

/// One node of the tree.
struct Frame {
  std::string name;
  int parent = -1;  ///< parent frame index, -1 = the inertial frame I
  JointType joint = JointType::Fixed;
  int coord = -1;                          ///< index of its coordinate, -1 for Fixed
  Mat3 R_parent_joint = Mat3::Identity();  ///< joint-frame axes in parent axes (proper rotation)
  Vec3 p_parent_joint = Vec3::Zero();      ///< joint-frame origin in the parent frame, m
  double mass = 0.0;                       ///< kg (0: massless frame)
  Vec3 com = Vec3::Zero();                 ///< centre of mass in this frame, m
  Mat3 inertia_com = Mat3::Zero();         ///< inertia about the CoM, this frame's axes, kg·m²
};

/// One coordinate (one elementary joint).
struct Coordinate {
  std::string name;
  int frame = -1;  ///< the frame it moves
  JointType type = JointType::Rx;
  Role role = Role::Free;
  double lock_value = 0.0;  ///< Locked: its constant value, rad or m
  double K = 0.0;           ///< joint spring stiffness, N·m/rad or N/m (>= 0)
  double C = 0.0;           ///< joint damping, N·m·s/rad or N·s/m (>= 0; > 0 if massless)
  double q_rest = 0.0;      ///< spring rest value, rad or m
  int rest_ref = -1;        ///< coordinate whose value shifts the rest value, -1 = none
  double rest_gain = 0.0;   ///< q_rest,eff = q_rest + rest_gain * q[rest_ref]
};

/// Point-to-point spring between a point of frame a and a point of frame b (points in those
/// frames' axes, m): F = K (L − L0) along the line, on each point towards the other.
/// L0 = 0 gives the linear spring F_a = K (p_b − p_a), defined even at L = 0.
struct PointSpring {
  std::string name;
  int frame_a = -1;
  Vec3 p_a = Vec3::Zero();
  int frame_b = -1;
  Vec3 p_b = Vec3::Zero();
  double K = 0.0;   ///< N/m
  double L0 = 0.0;  ///< rest length, m
};

/// The constant model. Built (and validated) by ModelBuilder::build().
struct Model {
  std::vector<Frame> frames;
  std::vector<Coordinate> coords;
  std::vector<PointSpring> springs;
  Vec3 gravity_I{0.0, 0.0, 9.81};  ///< m/s², inertial frame
  int nq = 0;                      ///< number of coordinates (= coords.size())

  // Derived at build time.
  std::vector<int> free;             ///< indices of Free coordinates, increasing
  std::vector<int> driven;           ///< Prescribed and Locked coordinates, increasing
  std::vector<int> massless;         ///< MasslessFirstOrder coordinates, increasing
  std::vector<double> subtree_mass;  ///< per frame: mass of its subtree, kg
  int reference_frame = -1;          ///< first massive frame: its origin is the point about which
                                     ///< composite inertias are formed (conditioning far from 0)

  int frame_index(const std::string& name) const;  ///< throws InputError if unknown
  int coord_index(const std::string& name) const;  ///< throws InputError if unknown
  double total_mass() const;
  /// A q (nq) with Locked coordinates at their lock value, all others 0.
  VecX neutral_q() const;
};

/// Builds a Model step by step; build() checks it and returns the constant Model.
class ModelBuilder {
 public:
  ModelBuilder() = default;
  /// Starts from an existing model, e.g. to change coordinate roles for a scenario.
  explicit ModelBuilder(Model m) : m_(std::move(m)) {}
  /// Adds a frame on `parent` (-1 = inertial frame) through an elementary joint whose joint
  /// frame sits at p_parent (m, parent axes) with axes R_parent (parent axes). Returns the
  /// frame index; its coordinate (if not Fixed) is Model::frames[i].coord, role Free.
  int add_frame(const std::string& name, int parent, JointType joint,
                const Vec3& p_parent = Vec3::Zero(), const Mat3& R_parent = Mat3::Identity());
  /// Sets the frame's inertia: mass (kg), CoM in the frame (m), inertia about the CoM in the
  /// frame's axes (kg·m², symmetric positive semi-definite).
  void set_body(int frame, double mass, const Vec3& com, const Mat3& inertia_com);
  /// Sets a coordinate's role (lock_value: rad or m, used by Locked only).
  void set_role(int coord, Role role, double lock_value = 0.0);
  /// Joint spring/damper on a coordinate: τ = −K (q − q_rest) − C q̇ (SI per joint type).
  void set_joint_spring(int coord, double K, double C, double q_rest = 0.0);
  /// Rest value coupling: q_rest,eff = q_rest + gain * q[ref_coord].
  void set_rest_coupling(int coord, int ref_coord, double gain);
  /// Adds a point-to-point spring (points in the frames' axes, m; K N/m; L0 m). Returns index.
  int add_point_spring(const std::string& name, int frame_a, const Vec3& p_a, int frame_b,
                       const Vec3& p_b, double K, double L0);
  /// Gravity acceleration in frame I, m/s².
  void set_gravity(const Vec3& g_I);

  int coord_of(int frame) const;  ///< coordinate of a frame (-1 for Fixed)
  int frame_count() const { return static_cast<int>(m_.frames.size()); }

  /// Validates (massless coordinates: C > 0 and massless subtrees with no Free coordinate
  /// below; Free coordinates carry mass in their subtree; proper rotations; indices in range)
  /// and returns the Model. Throws InputError naming the frame or coordinate.
  Model build() const;

 private:
  Model m_;
};

}  // namespace flapsim::multibody
