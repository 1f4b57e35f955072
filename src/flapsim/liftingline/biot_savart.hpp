// Regularised Biot-Savart kernels for the line's own vorticity (bound segments and the sheet
// shed during the current step) and for particle wakes in the validation driver.
//
// Straight filament segment a->b of circulation C (m^2/s), at point x (all m, frame D), with
// the cutoff of van Garrel (2003): with r1 = x - a, r2 = x - b, r0 = b - a,
//   u = C/(4 pi) (|r1| + |r2|) (r1 x r2) / (|r1||r2| (|r1||r2| + r1.r2) + (delta^2/2) |r0|^2),
// which near the middle of a long segment is the 2-D profile C d / (2 pi (d^2 + delta^2)) at
// distance d: delta is the core radius. It is smooth everywhere, zero on the segment's own line.
//
// Particle of strength alpha (m^3/s) at xp: the high-order algebraic (Winckelmans-Leonard)
// kernel of radius sigma,
//   u = -(1/(4 pi)) (r x alpha) (|r|^2 + 5/2 sigma^2) / (|r|^2 + sigma^2)^(5/2),  r = x - xp.
#pragma once

#include "flapsim/core/types.hpp"

namespace flapsim::liftingline {

/// Velocity (m/s) at x induced by the segment a->b of unit circulation, core radius delta (m,
/// > 0).
Vec3 segment_velocity(const Vec3& a, const Vec3& b, const Vec3& x, double delta);

/// Velocity (m/s) at x induced by a particle of strength alpha at xp, radius sigma (m, > 0).
Vec3 particle_velocity(const Vec3& xp, const Vec3& alpha, const Vec3& x, double sigma);

}  // namespace flapsim::liftingline
