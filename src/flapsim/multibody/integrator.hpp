// multibody: time integration of the state.
//
// The integrated vector is y = [q_f, q̇_f, q_m]: free coordinates (second order) and massless
// first-order coordinates. Prescribed coordinates come from a function of time, Locked ones sit
// at their lock value. The classical Runge–Kutta scheme (RK4: 4 evaluations of
// hybrid_dynamics per step, global error O(dt⁴)) advances y; loads are held constant over the
// step (inertial components, points fixed in their frames).
#pragma once

#include <functional>

#include "flapsim/multibody/dynamics.hpp"

namespace flapsim::multibody {

/// Writes q (rad or m), q̇ and q̈ of the Prescribed coordinates at time t (s) into the full
/// (nq) vectors; must leave other entries untouched.
using PrescribedMotion = std::function<void(double t, VecX& q, VecX& qd, VecX& qdd)>;

class Integrator {
 public:
  explicit Integrator(const Model& m);

  /// Sets the driven coordinates of s at time s.t (prescribed from `motion`, which may be empty
  /// when no coordinate is Prescribed; locked at lock value) and runs hybrid_dynamics; writes
  /// the massless rates into s.qd. After it, d holds qdd, tau, and positions and velocities of
  /// every frame at s (with the massless rates).
  void evaluate(const Model& m, const PrescribedMotion& motion, const Loads& loads, State& s,
                Data& d);
  /// One RK4 step of dt (s): advances s (q, qd, t). Driven coordinates of s are set at the new
  /// time; massless entries of s.qd hold the last stage's rate (call evaluate() for the exact
  /// rate, torques and kinematics at the new state).
  void step_rk4(const Model& m, const PrescribedMotion& motion, const Loads& loads, double dt,
                State& s, Data& d);

  /// Number of integrated unknowns (2 nf + nm).
  int size() const { return static_cast<int>(y0_.size()); }

 private:
  void pack(const Model& m, const State& s, VecX& y) const;
  void unpack(const Model& m, const VecX& y, State& s) const;
  void derivative(const Model& m, const PrescribedMotion& motion, const Loads& loads, State& s,
                  Data& d, VecX& dy);
  VecX y0_, y_, k1_, k2_, k3_, k4_;
  VecX qdd_driven_;
};

}  // namespace flapsim::multibody
