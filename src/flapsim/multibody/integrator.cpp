// multibody: RK4 integration of y = [q_f, q̇_f, q_m] (see integrator.hpp).
#include "flapsim/multibody/integrator.hpp"

#include <cmath>
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/core/fault.hpp"
#include "flapsim/multibody/kinematics.hpp"

namespace flapsim::multibody {
namespace {

// Sets the driven coordinates of s at time t; qdd receives the prescribed accelerations.
void set_driven(const Model& m, const PrescribedMotion& motion, double t, State& s, VecX& qdd) {
  bool any_prescribed = false;
  for (int c : m.driven) {
    if (m.coords[c].role == Role::Locked) {
      s.q[c] = m.coords[c].lock_value;
      s.qd[c] = 0.0;
      qdd[c] = 0.0;
    } else {
      any_prescribed = true;
    }
  }
  if (any_prescribed) {
    FLAPSIM_CHECK(static_cast<bool>(motion),
                  "Integrator: the model has prescribed coordinates but no PrescribedMotion");
    motion(t, s.q, s.qd, qdd);
  }
}

}  // namespace

Integrator::Integrator(const Model& m) {
  const int n = 2 * static_cast<int>(m.free.size()) + static_cast<int>(m.massless.size());
  for (VecX* v : {&y0_, &y_, &k1_, &k2_, &k3_, &k4_}) v->setZero(n);
  qdd_driven_.setZero(m.nq);
}

void Integrator::pack(const Model& m, const State& s, VecX& y) const {
  const int nf = static_cast<int>(m.free.size());
  for (int a = 0; a < nf; ++a) {
    y[a] = s.q[m.free[a]];
    y[nf + a] = s.qd[m.free[a]];
  }
  for (std::size_t b = 0; b < m.massless.size(); ++b) y[2 * nf + b] = s.q[m.massless[b]];
}

void Integrator::unpack(const Model& m, const VecX& y, State& s) const {
  const int nf = static_cast<int>(m.free.size());
  for (int a = 0; a < nf; ++a) {
    s.q[m.free[a]] = y[a];
    s.qd[m.free[a]] = y[nf + a];
  }
  for (std::size_t b = 0; b < m.massless.size(); ++b) s.q[m.massless[b]] = y[2 * nf + b];
}

void Integrator::derivative(const Model& m, const PrescribedMotion& motion, const Loads& loads,
                            State& s, Data& d, VecX& dy) {
  set_driven(m, motion, s.t, s, qdd_driven_);
  hybrid_dynamics(m, s, qdd_driven_, loads, d);
  const int nf = static_cast<int>(m.free.size());
  for (int a = 0; a < nf; ++a) {
    dy[a] = s.qd[m.free[a]];
    dy[nf + a] = d.qdd[m.free[a]];
  }
  for (std::size_t b = 0; b < m.massless.size(); ++b) {
    const int c = m.massless[b];
    dy[2 * nf + b] = d.rate[c];
    s.qd[c] = d.rate[c];
  }
}

void Integrator::evaluate(const Model& m, const PrescribedMotion& motion, const Loads& loads,
                          State& s, Data& d) {
  FLAPSIM_CHECK(s.q.size() == m.nq && s.qd.size() == m.nq, "Integrator: state has wrong size");
  set_driven(m, motion, s.t, s, qdd_driven_);
  hybrid_dynamics(m, s, qdd_driven_, loads, d);
  for (int c : m.massless) s.qd[c] = d.rate[c];
  forward_kinematics(m, s.q, s.qd, d);  // velocities of massless frames with their new rates
}

void Integrator::step_rk4(const Model& m, const PrescribedMotion& motion, const Loads& loads,
                          double dt, State& s, Data& d) {
  FLAPSIM_CHECK(s.q.size() == m.nq && s.qd.size() == m.nq, "Integrator: state has wrong size");
  FLAPSIM_CHECK(dt > 0.0, "Integrator: dt must be > 0");
  const double t0 = s.t;
  pack(m, s, y0_);
  derivative(m, motion, loads, s, d, k1_);
  y_ = y0_ + 0.5 * dt * k1_;
  unpack(m, y_, s);
  s.t = t0 + 0.5 * dt;
  derivative(m, motion, loads, s, d, k2_);
  y_ = y0_ + 0.5 * dt * k2_;
  unpack(m, y_, s);
  derivative(m, motion, loads, s, d, k3_);
  y_ = y0_ + dt * k3_;
  unpack(m, y_, s);
  s.t = t0 + dt;
  derivative(m, motion, loads, s, d, k4_);
  y_ = y0_ + (dt / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  if (y_.size() > 0 && fault::inject("body")) y_[0] = std::nan("");  // tests (core/fault.hpp)
  unpack(m, y_, s);
  for (int a = 0; a < y_.size(); ++a)
    if (!std::isfinite(y_[a]))
      throw RunError(-1, "multibody.state",
                     "non-finite state after an RK4 step at t = " + std::to_string(s.t));
  set_driven(m, motion, s.t, s, qdd_driven_);
}

}  // namespace flapsim::multibody
