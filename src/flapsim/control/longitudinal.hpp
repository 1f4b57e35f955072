// The closed loop of figure 10: three controllers (PI on v_Z, PI on v_X, PID on theta) turn
// the errors of the period-averaged state into force demands dF = [F_Z, F_X, M_Y], which the
// pseudo-inverse of S turns into gait changes with the pitch compensation of eq. 11:
//   q = q_eq + S+ dF - theta_bar e_{q0_sY}.
// Frames and signs: those of the outputs in S (the bird's frame I: X forward, Z down, M_Y about
// +Y, nose up > 0); v_Z is positive downwards like F_Z, so each loop's plant is v' = F/m
// (eq. 9) with no sign flip. Gait vector order (paper): [q0_sY, A_sY, A_sX, q0_sZ] (rad).
#pragma once

#include "flapsim/control/pid.hpp"
#include "flapsim/core/types.hpp"

namespace flapsim::control {

/// What the controller is built from; it does not change during a run.
struct LongitudinalModel {
  MatX S;       ///< 3 x 4 sensitivity matrix (rows F_Z, F_X, M_Y; eq. 8)
  MatX S_pinv;  ///< its pseudo-inverse (4 x 3)
  VecX q_eq;    ///< equilibrium gait (rad), the linearisation point
  PidGains z, x, theta;
  int pitch_index = 0;           ///< index of q0_sY in the gait vector
  bool compensate_pitch = true;  ///< eq. 11's subtraction of theta_bar (false: q = q_eq + S+ dF)
};

/// Gains by the paper's pole placement: translations with double pole -a_translation (1/s) for
/// mass_kg, pitch with triple pole -a_pitch (1/s) for inertia_kg_m2 about Y. vz_damping (N s/m,
/// >= 0): the sink-rate damping -dF_Z/dv_Z the v_Z loop's plant is given (pi_damped_gains; 0:
/// the paper's integrator plant, eq. 9).
LongitudinalModel longitudinal_model(const MatX& S, const VecX& q_eq, double mass_kg,
                                     double inertia_kg_m2, double a_translation_per_s,
                                     double a_pitch_per_s, double vz_damping_N_s_per_m = 0.0);

/// Period-averaged state and references: velocities (m/s, frame I) and pitch (rad).
struct LongitudinalState {
  double v_z = 0, v_x = 0, theta = 0;
};

class LongitudinalController {
 public:
  explicit LongitudinalController(const LongitudinalModel& model);
  /// One control update after dt_s (s): returns the gait q (rad) to fly next.
  VecX update(const LongitudinalState& reference, const LongitudinalState& measured, double dt_s);
  /// The last force demand dF = [F_Z, F_X, M_Y] (N, N, N m).
  const Vec3& force_demand() const { return dF_; }
  const LongitudinalModel& model() const { return model_; }

  /// What update() changes (checkpoints): the three loops and the last demand.
  struct State {
    Pid::State z, x, theta;
    Vec3 dF = Vec3::Zero();  ///< N, N, N m
  };
  State state() const { return {z_.state(), x_.state(), theta_.state(), dF_}; }
  void restore(const State& s);

 private:
  LongitudinalModel model_;
  Pid z_, x_, theta_;
  Vec3 dF_ = Vec3::Zero();
};

}  // namespace flapsim::control
