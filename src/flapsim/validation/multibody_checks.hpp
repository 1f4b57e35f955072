// Validation of the multibody engine against exact references (cases multibody-energy,
// multibody-inverse, multibody-analytic, and the engine's tests): each experiment returns the
// measured numbers; the verdicts compare them with the tolerances below (the defaults of the
// cases' check.* keys).
#pragma once

#include <vector>

#include "flapsim/multibody/model.hpp"
#include "flapsim/multibody/state.hpp"

namespace flapsim::validation {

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
EnergyConvergence energy_convergence(const multibody::Model& m, const multibody::State& s0,
                                     double dt0, int levels, double duration);
/// multibody-energy: every measured order at least this (RK4 is 4; 0.3 margin for
/// pre-asymptotic steps).
inline constexpr double kEnergyMinOrder = 3.7;
bool passed(const EnergyConvergence& r, double min_order = kEnergyMinOrder);

// ---- inverse vs forward dynamics, mass matrix ---------------------------------------------
struct InverseCheck {
  double max_torque_error_rel = 0.0;  ///< max |τ_rnea − τ_applied| / |τ_applied| on the trajectory
  double max_asymmetry_rel = 0.0;      ///< max ‖M − Mᵀ‖ / ‖M‖ at random states
  double min_eigenvalue_rel = 0.0;     ///< min over states of λ_min(M) / λ_max(M) (> 0: SPD)
  double max_kinetic_error_rel = 0.0;  ///< max |½ q̇ᵀ M q̇ − T| / T at random states
  int trajectory_samples = 0, random_states = 0;
};
/// On a random tree (multibody::samples::random_tree(seed, frames)): forward dynamics (ABA)
/// trajectory by RK4 under time-varying joint torques τ_i(t) = 0.5 sin(3t + i) N·m for `steps`
/// steps of dt (s); inverse dynamics (RNEA) at every `every`-th state. Then `states` random states
/// for M.
InverseCheck inverse_check(unsigned seed, int frames, int steps, double dt, int every, int states);
/// multibody-inverse: exact algorithms, so round-off only. Relative torque error, relative
/// kinetic-energy error, relative asymmetry of M.
inline constexpr double kInverseTorqueTolerance = 1e-9;
inline constexpr double kInverseEnergyTolerance = 1e-12;
inline constexpr double kMassMatrixAsymmetryTolerance = 1e-14;
/// Torques and kinetic energy within the tolerances, M symmetric and positive definite.
bool passed(const InverseCheck& r, double torque_tolerance = kInverseTorqueTolerance,
            double energy_tolerance = kInverseEnergyTolerance);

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

/// multibody-analytic: max relative error of the period and of the precession rate.
inline constexpr double kAnalyticTolerance = 1e-6;
bool passed(const PendulumPeriod& pendulum, const Precession& top,
            double tolerance = kAnalyticTolerance);

}  // namespace flapsim::validation
