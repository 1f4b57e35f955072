// multibody: energy and momentum of the whole tree (inertial frame I). All need
// forward_kinematics with velocities first (massless frames contribute nothing).
#pragma once

#include "flapsim/multibody/state.hpp"

namespace flapsim::multibody {

/// Kinetic energy T = Σ ½ m |v_c|² + ½ ωᵀ I_c ω, J.
double kinetic_energy(const Model& m, const Data& d);
/// Potential energy V, J: gravity (−Σ m g·c), joint springs ½ K (q − q_rest,eff)², point
/// springs ½ K (L − L0)². q (nq).
double potential_energy(const Model& m, const VecX& q, const Data& d);
/// Linear momentum Σ m v_c, kg·m/s, I.
Vec3 linear_momentum(const Model& m, const Data& d);
/// Angular momentum about the fixed point x_I (m, I): Σ (c − x) × m v_c + I_c ω, kg·m²/s, I.
Vec3 angular_momentum(const Model& m, const Data& d, const Vec3& x_I);
/// Centre of mass of the tree, m, I (needs positions only).
Vec3 center_of_mass(const Model& m, const Data& d);

}  // namespace flapsim::multibody
