// PI and PID controllers with critically damped pole placement (section 4.3).
// With the allocation of eq. 11 the controlled plant of each degree of freedom is, in the
// period-averaged sense (eq. 9), an integrator v' = F/m for the translations and a double
// integrator theta'' = M/I_Y for the pitch. A PI controller on the velocity error gives the
// closed-loop denominator s^2 + s kP/m + kI/m (eq. 14); placing a double pole at -a (eq. 15)
// gives kP = 2 a m, kI = a^2 m. A PID on the pitch error gives s^3 + s^2 kD/I + s kP/I + kI/I
// (eq. 16); a triple pole at -a gives kD = 3 a I, kP = 3 a^2 I, kI = a^3 I.
// The paper's poles: a = 1/(5T) = 0.8 1/s for the translations, a = 1/(3T) = 1.3 1/s for pitch.
#pragma once

namespace flapsim::control {

struct PidGains {
  double kp = 0;  ///< proportional (output unit per error unit)
  double ki = 0;  ///< integral (output unit per error unit per s)
  double kd = 0;  ///< derivative (output unit per error unit times s)
};

/// Eq. 14-15: PI gains (N s/m, N/m) for a velocity loop of a body of mass_kg, double pole at
/// -pole_per_s.
PidGains pi_critical_gains(double pole_per_s, double mass_kg);
/// PI gains (N s/m, N/m) for a velocity loop whose plant damps itself, m v' = F - c v (c in
/// N s/m: e.g. a sinking bird's lift rises with the sink rate). Closed loop
/// m s^2 + (c + kP) s + kI. With c <= 2 a m the double pole at -a: kP = 2 a m - c, kI = a^2 m
/// (c = 0: eq. 15). With c > 2 a m the damping alone already exceeds the double pole's: kP = 0
/// and the poles are -a and -(c/m - a), kI = a (c - a m). The slow pole is -a either way.
PidGains pi_damped_gains(double pole_per_s, double mass_kg, double damping_N_s_per_m);
/// Eq. 16: PID gains (N m/rad, N m/(rad s), N m s/rad) for the pitch loop of a body of moment
/// of inertia inertia_kg_m2 about Y, triple pole at -pole_per_s.
PidGains pid_critical_gains(double pole_per_s, double inertia_kg_m2);

/// Discrete PID acting on an error sampled every dt: integral by the trapezoidal rule,
/// derivative by the backward difference of the error (so a step of the reference gives the
/// kick that the continuous C(s) = kD s + kP + kI/s implies). Output = kP e + kI int e + kD e'.
class Pid {
 public:
  explicit Pid(const PidGains& gains) : g_(gains) {}
  /// Advances by dt_s (> 0) with the new error and returns the controller output.
  double update(double error, double dt_s);
  /// Output for the current state without advancing (error as of the last update).
  double output() const { return out_; }
  double integral() const { return integral_; }
  const PidGains& gains() const { return g_; }
  /// Sets the integral (e.g. to start at a trim output) and forgets the last error.
  void reset(double integral = 0);

  /// What update() changes (checkpoints): restore(state()) on a Pid of the same gains
  /// continues exactly like this one.
  struct State {
    double integral = 0;  ///< int e dt (error unit times s)
    double last_error = 0;
    bool started = false;  ///< last_error is a sample (the derivative has a difference)
    double out = 0;        ///< the last output
  };
  State state() const { return {integral_, last_error_, started_, out_}; }
  void restore(const State& s) {
    integral_ = s.integral, last_error_ = s.last_error, started_ = s.started, out_ = s.out;
  }

 private:
  PidGains g_;
  double integral_ = 0;
  double last_error_ = 0;
  bool started_ = false;
  double out_ = 0;
};

}  // namespace flapsim::control
