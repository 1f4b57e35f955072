// multibody: sample models built in code, for tests, benchmarks and validation cases (as
// Pinocchio's sample models): random trees, a passive spring tree, and an 18-coordinate two-arm
// tree (a 6-DoF base carrying two 6-joint arms of cylinders) optionally with massless
// spring/damper vanes linked by point springs.
#pragma once

#include <vector>

#include "flapsim/multibody/integrator.hpp"
#include "flapsim/multibody/model.hpp"

namespace flapsim::multibody::samples {

/// Inertia about the CoM of a solid cylinder of mass m (kg), radius r (m), length l (m) along
/// local axis k (0 X, 1 Y, 2 Z), kg·m².
Mat3 cylinder_inertia(double m, double r, double l, int k);
/// Inertia about the centre of a solid ellipsoid of mass m (kg), semi-axes a, b, c (m) along
/// X, Y, Z, kg·m².
Mat3 ellipsoid_inertia(double m, double a, double b, double c);
/// Rotation of angle a (rad) about the axis u (normalised here).
Mat3 rot(const Vec3& u, double a);

/// A random tree of n frames: random joint types (two thirds rotations), placements and
/// inertias; every third frame that has children is massless. All coordinates Free, gravity
/// on; random joint springs and dampers when with_springs.
Model random_tree(unsigned seed, int n = 12, bool with_springs = true);

/// A passive 3D tree (3 coordinates: rod on Ry, second rod on Rx, slider on Tz), joint springs,
/// gravity, a point spring to a fixed anchor; no damping. Energy is conserved.
Model passive_tree();

/// Frames and coordinates of the two-arm tree (indices into Model::frames / coords).
struct TwoArmTree {
  Model model;
  int base = -1;  ///< frame of the base body (after Tx Ty Tz Rz Ry Rx)
  int arm[2] = {-1, -1}, forearm[2] = {-1, -1}, hand[2] = {-1, -1};  ///< [0] right, [1] left
  int sY[2], sX[2], sZ[2], eZ[2], wY[2], wZ[2];  ///< coordinates of the arm joints
  std::vector<int> vane_frames;  ///< massless vane frames (tips at vane_tip in them)
  Vec3 vane_tip = Vec3(-0.2, 0.0, 0.0);
};

/// The 18-coordinate two-arm tree: base 1.1 kg ellipsoid (semi-axes 0.15, 0.06, 0.06 m) on
/// Tx Ty Tz Rz Ry Rx; each arm: shoulder Ry Rx Rz, elbow Rz, wrist Ry Rz, segments as cylinders
/// along the local span axis (lengths 0.134, 0.162, 0.084 m, masses 0.02, 0.02, 0.01 kg,
/// radius 8 mm); right arm along +Y, left along −Y. Base coordinates Free; arm coordinates Free
/// when arms_free, else Prescribed. With vanes_per_arm > 0, massless vanes (two first-order
/// rotations each: Rx with K = 8 N·m/rad, C = 0.04 N·m·s/rad; Rz with C = 0.04) hang along the
/// arm, tips linked by point springs (100 N/m), the two innermost across (500 N/m, L0 0.05 m).
TwoArmTree two_arm_tree(bool arms_free, int vanes_per_arm = 0, bool gravity = true);

/// Smooth periodic motion of the arm coordinates, q = q0 + A sin(2π f t + φ) per coordinate,
/// mirror-symmetric between the arms; sX mean sx0 (rad) and amplitude amp (rad),
/// frequency freq (Hz). The returned function refers to t, which must outlive it.
PrescribedMotion arm_motion(const TwoArmTree& t, double sx0, double amp, double freq);

}  // namespace flapsim::multibody::samples
