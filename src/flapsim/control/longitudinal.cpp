#include "flapsim/control/longitudinal.hpp"

#include "flapsim/control/allocation.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::control {

LongitudinalModel longitudinal_model(const MatX& S, const VecX& q_eq, double mass_kg,
                                     double inertia_kg_m2, double a_translation_per_s,
                                     double a_pitch_per_s, double vz_damping_N_s_per_m) {
  FLAPSIM_CHECK(S.rows() == 3 && S.cols() == q_eq.size(),
                "longitudinal_model: S must be 3 x (gait size)");
  LongitudinalModel m;
  m.S = S;
  m.S_pinv = pseudo_inverse(S);
  m.q_eq = q_eq;
  m.z = pi_damped_gains(a_translation_per_s, mass_kg, vz_damping_N_s_per_m);
  m.x = pi_critical_gains(a_translation_per_s, mass_kg);
  m.theta = pid_critical_gains(a_pitch_per_s, inertia_kg_m2);
  return m;
}

LongitudinalController::LongitudinalController(const LongitudinalModel& model)
    : model_(model), z_(model.z), x_(model.x), theta_(model.theta) {}

VecX LongitudinalController::update(const LongitudinalState& reference,
                                    const LongitudinalState& measured, double dt_s) {
  dF_[0] = z_.update(reference.v_z - measured.v_z, dt_s);
  dF_[1] = x_.update(reference.v_x - measured.v_x, dt_s);
  dF_[2] = theta_.update(reference.theta - measured.theta, dt_s);
  return model_.q_eq + allocate_gait(model_.S_pinv, dF_,
                                     model_.compensate_pitch ? measured.theta : 0.0,
                                     model_.pitch_index);
}

void LongitudinalController::restore(const State& s) {
  z_.restore(s.z), x_.restore(s.x), theta_.restore(s.theta);
  dF_ = s.dF;
}

}  // namespace flapsim::control
