#include "flapsim/control/pid.hpp"

#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::control {

PidGains pi_critical_gains(double pole_per_s, double mass_kg) {
  FLAPSIM_CHECK(pole_per_s > 0 && mass_kg > 0, "PI gains need a > 0 and m > 0");
  return {2 * pole_per_s * mass_kg, pole_per_s * pole_per_s * mass_kg, 0.0};  // eq. 14-15
}

PidGains pi_damped_gains(double pole_per_s, double mass_kg, double damping_N_s_per_m) {
  FLAPSIM_CHECK(pole_per_s > 0 && mass_kg > 0 && damping_N_s_per_m >= 0,
                "PI gains need a > 0, m > 0 and c >= 0");
  const double a = pole_per_s, m = mass_kg, c = damping_N_s_per_m;
  if (c <= 2 * a * m) return {2 * a * m - c, a * a * m, 0.0};
  return {0.0, a * (c - a * m), 0.0};
}

PidGains pid_critical_gains(double pole_per_s, double inertia_kg_m2) {
  FLAPSIM_CHECK(pole_per_s > 0 && inertia_kg_m2 > 0, "PID gains need a > 0 and I > 0");
  const double a = pole_per_s, I = inertia_kg_m2;
  return {3 * a * a * I, a * a * a * I, 3 * a * I};  // eq. 16 against (s + a)^3
}

double Pid::update(double error, double dt_s) {
  FLAPSIM_CHECK(dt_s > 0 && std::isfinite(error), "Pid::update needs dt > 0 and a finite error");
  const double de = started_ ? (error - last_error_) / dt_s : 0.0;
  if (started_) integral_ += 0.5 * (error + last_error_) * dt_s;
  last_error_ = error;
  started_ = true;
  out_ = g_.kp * error + g_.ki * integral_ + g_.kd * de;
  return out_;
}

void Pid::reset(double integral) {
  integral_ = integral;
  started_ = false;
  last_error_ = 0;
  out_ = g_.ki * integral_;
}

}  // namespace flapsim::control
