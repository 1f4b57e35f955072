// Body drag (paper eq. 5): D = C_D,body * 1/2 rho U^2 S_b, applied at the body's centre of
// gravity along the air velocity relative to the body.
//
// The coefficient and the frontal area come from the scenario (the ibis: C_D,body = 0.291,
// S_b = 9.19e-3 m^2, paper section 3, after Pennycuick); nothing is hard-coded here.
#pragma once

#include "flapsim/core/types.hpp"

namespace flapsim::geometry {

struct BodyDragParams {
  double cd_body;       // C_D,body, dimensionless
  double frontal_area;  // S_b, m^2
};

/// Drag force (N) on the body, eq. 5: C_D 1/2 rho |u_rel| u_rel S_b.
/// rho: air density, kg/m^3. u_rel: velocity of the air relative to the body's centre of gravity
/// (air velocity minus body velocity), m/s, any frame (the force is in the same frame).
Vec3 body_drag(const BodyDragParams& params, double rho, const Vec3& u_rel);

}  // namespace flapsim::geometry
