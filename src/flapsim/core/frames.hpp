// Frames, units and sign conventions of flapsim, stated once (DESIGN.md "Conventions").
//
// Units: SI everywhere inside the code (m, s, kg, N, rad). Degrees appear only at the edges:
// scenario files and CSV columns whose names end in `_deg`.
//
// Frames (suffix on a variable says the frame its components are expressed in):
//   I  inertial frame, as in aerodynamics: X forward (flight direction), Y toward the right
//      wing, Z down. Gravity is +Z: g_I = (0, 0, +9.81) m/s^2.
//   D  flow domain: translates at the constant reference speed U0 along +X_I, axes parallel to
//      I. Inside D the free stream is (-U0, 0, 0); the bird's free body coordinates move it
//      within D. Positions in D: x_D = x_I - (U0 t, 0, 0).
//   B  the bird's body; other bodies and joints use their model names.
// Rotations: R_AB maps components in B to components in A (v_A = R_AB v_B); X_AB is a pose.
// Right wing is modelled; the left wing is its mirror image through the XZ plane.
#pragma once

#include "flapsim/core/types.hpp"

namespace flapsim {

/// Standard gravity magnitude, m/s^2 (the direction is +Z in frame I).
inline constexpr double kStandardGravity = 9.81;

}  // namespace flapsim
