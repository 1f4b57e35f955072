// multibody: validation experiments against analytic references, shared by the unit tests and
// the `flapsim validate` cases (multibody-energy, multibody-inverse, multibody-analytic). Each
// returns the measured numbers; the callers compare them with their tolerances.
#pragma once

#include <vector>

#include "flapsim/multibody/model.hpp"
#include "flapsim/multibody/state.hpp"

namespace flapsim::multibody::checks {

// ---- energy conservation and its convergence order ---------------------------------------
struct EnergyConvergence {
  double E0 = 0.0;                ///< initial total energy, J
  std::vector<double> dt;         ///< step sizes, s (dt0, dt0/2, ...)
  std::vector<double> max_error;  ///< max |E(t) − E0| over the run for each dt, J
  std::vector<double> order;      ///< log2(err[i] / err[i+1])
  std::vector<double> t, E;       ///< energy history at the finest dt (s, J)
};
/// Integrates a passive model (no damping, no prescribed coordinates) from s0 with RK4 for
/// `duration` (s) at dt0, dt0/2, ... (`levels` step sizes).
EnergyConvergence energy_convergence(const Model& m, const State& s0, double dt0, int levels,
                                     double duration);

// ---- inverse vs forward dynamics, mass matrix ---------------------------------------------
struct InverseCheck {
  double max_torque_error_rel = 0.0;  ///< max |τ_rnea − τ_applied| / |τ_applied| on the trajectory
  double max_asymmetry_rel = 0.0;      ///< max ‖M − Mᵀ‖ / ‖M‖ at random states
  double min_eigenvalue_rel = 0.0;     ///< min over states of λ_min(M) / λ_max(M) (> 0: SPD)
  double max_kinetic_error_rel = 0.0;  ///< max |½ q̇ᵀ M q̇ − T| / T at random states
  int trajectory_samples = 0, random_states = 0;
};
/// On a random tree (samples::random_tree(seed, frames)): forward dynamics (ABA) trajectory by
/// RK4 under time-varying joint torques τ_i(t) = 0.5 sin(3t + i) N·m for `steps` steps of dt
/// (s); inverse dynamics (RNEA) at every `every`-th state. Then `states` random states for M.
InverseCheck inverse_check(unsigned seed, int frames, int steps, double dt, int every, int states);

// ---- closed-form cases ---------------------------------------------------------------------
struct PendulumPeriod {
  double period = 0.0, reference = 0.0, rel_error = 0.0;  ///< s, s, −
};
/// Rod of mass (kg), length (m) and radius (m) pivoting about Y at one end in gravity g (m/s²),
/// released at amplitude (rad): period from successive zero crossings (Hermite-interpolated)
/// with RK4 step dt (s) vs 2π√(I_pivot/(m g L/2))(1 + θ0²/16).
PendulumPeriod pendulum_period(double mass, double length, double radius, double amplitude,
                               double g, double dt);

struct Precession {
  double rate = 0.0, reference = 0.0, rel_error = 0.0;  ///< rad/s, rad/s, −
};
/// Torque-free axisymmetric body (transverse It, axial Ia, kg·m²; mass kg; CoM offset from the
/// frame origin) on a free 6-DoF chain Tx Ty Tz Rz Rx Ry, spinning at `spin` (rad/s) about its
/// axis with a small transverse rate: precession rate of the axis about H vs |H| / It,
/// integrated with RK4 step dt (s) for `duration` (s).
Precession torque_free_precession(double It, double Ia, double mass, double spin, double dt,
                                  double duration);

}  // namespace flapsim::multibody::checks
