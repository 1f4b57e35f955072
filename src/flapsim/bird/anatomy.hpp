// bird: the anatomy spec (paper sections 2.1, 3, 4.1 and appendix A; docs/bird.md).
//
// A plain struct in SI units (lengths m, masses kg, angles rad) with the Northern Bald Ibis of
// appendix A as defaults, and the pigeon embodiment of section 4.1. The scenario layer fills it
// from TOML; build_bird (bird.hpp) turns it into a multibody Model. Nothing here reads files.
//
// Wing (right wing; the left one is its mirror through the XZ plane): arm, forearm, hand along
// the local +Y axis of their frames when the wing is extended; X forward, Z down (as frame I).
// Control-feathers, tip to root: p3 (rigid on the hand tip, aligned with the hand), p2, p1 on
// the hand, s1, s2 on the forearm, s3, s4 on the arm; each attached at a fraction of its bone.
#pragma once

#include <array>
#include <string>

#include "flapsim/core/types.hpp"

namespace flapsim::bird {

enum class Bone { Arm = 0, Forearm = 1, Hand = 2 };
const char* to_string(Bone b);

/// Feathers, tip to root (table 4 order).
enum FeatherId { kP3 = 0, kP2, kP1, kS1, kS2, kS3, kS4 };
inline constexpr int kFeathers = 7;
const char* feather_name(int i);  ///< "p3", "p2", ..., "s4"

struct FeatherSpec {
  double length = 0.0;  ///< m (table 4)
  Bone bone = Bone::Hand;
  double position = 0.0;  ///< attachment point as a fraction of the bone length from its root
  /// Rest orientation in the bone's wing plane: angle (rad) about the bone's Z axis from the
  /// backward direction −X (positive turns the right-wing feather tip inboard, toward −Y).
  /// p3 must be −π/2 (aligned with the hand). The spreading coordinate adds to it.
  double rest_spread = 0.0;
};

struct AnatomySpec {
  // ---- body: ellipsoid of revolution about X ------------------------------------------
  double body_mass = 1.1;                ///< kg (section 3)
  double body_frontal_area = 9.19e-3;    ///< m², S_b of section 3: π b c with b = c
  double body_drag_coefficient = 0.291;  ///< C_D,body of the body drag (eq. 5, section 3)
  /// m, the ellipsoid's length 2a along X: the ibis's length from bill to tail (70–80 cm),
  /// so that the body's pitch inertia is that of the whole bird's outline (docs/bird.md).
  double body_length = 0.72;
  /// Right shoulder in body axes, m (left: y negated). X: ahead of the CoG so that the fixed-body
  /// equilibrium at A_sY = 5 deg keeps figure 6's sweep q0_sZ = 30 deg (docs/control.md).
  Vec3 shoulder_B{0.19, 0.0541, 0.0};

  // ---- wing bones (cylinders) -----------------------------------------------------------
  double wing_mass = 0.05;  ///< kg per wing, split over the bones by length
  double l_arm = 0.134, l_forearm = 0.162, l_hand = 0.084;  ///< m (table 4)
  double bone_radius = 0.01;                                ///< m, radius of the mass cylinders

  // ---- control-feathers (massless) ------------------------------------------------------
  std::array<FeatherSpec, kFeathers> feathers;
  double K_camber = 8.0;   ///< N·m/rad, camber/twist spring (appendix A, "K_X")
  double C_camber = 0.04;  ///< N·m·s/rad (appendix A, "C_X")
  double C_spread = 0.04;  ///< N·m·s/rad, spreading damper (appendix A, "C_Y")
  /// s1's camber rest angle = gain · q_wY (appendix A: half the wrist pronation).
  double s1_rest_twist_gain = 0.5;

  // ---- tendons between neighbouring feather tips (table 5), rest length 0 --------------
  /// K (N/m) of p3–p2, p2–p1, p1–s1, s1–s2, s2–s3, s3–s4.
  std::array<double, kFeathers - 1> K_tendon{100.0, 100.0, 100.0, 100.0, 200.0, 300.0};
  double K_s4s4 = 500.0;  ///< N/m, tendon joining the two wings' s4 tips
  double L0_s4s4 = 0.05;  ///< m, its rest length

  /// Northern Bald Ibis (appendix A; the defaults above).
  static AnatomySpec ibis();
  /// Pigeon lengths of section 4.1 (l_a 4.54 cm, l_f 5.49 cm, l_h 3.36 cm, l_p3 20 cm); the
  /// other feathers keep the ibis proportions to p3 (scaled by 0.20/0.25); masses and body as
  /// the ibis (the pigeon is a kinematic embodiment only, fig. 6).
  static AnatomySpec pigeon();
};

/// Throws InputError (where = "anatomy") when a value is out of range (negative lengths,
/// fractions outside [0, 1], p3 not aligned with the hand, ...).
void validate(const AnatomySpec& a);

/// Ellipsoid semi-axes (a along X, b = c), m: b = c = sqrt(S_b/π), a = 3 m / (4 ρ S_b).
Vec3 body_semi_axes(const AnatomySpec& a);
/// Inertia about the CoM (kg·m², body axes) of the solid ellipsoid.
Mat3 body_inertia(const AnatomySpec& a);
/// Length (m) and mass (kg, wing_mass · l / Σ l) of a bone.
double bone_length(const AnatomySpec& a, Bone b);
double bone_mass(const AnatomySpec& a, Bone b);
/// Inertia (kg·m², bone axes, axis along Y) of the solid cylinder of a bone about its CoM.
Mat3 bone_inertia(const AnatomySpec& a, Bone b);

/// Pronation twist (rad) of the wing section at distance xi (m) from the elbow along the
/// forearm: the wrist's Y rotation spread uniformly, q_wY · xi / l_f (xi clamped to [0, l_f]).
double forearm_twist(const AnatomySpec& a, double xi, double q_wY);

}  // namespace flapsim::bird
