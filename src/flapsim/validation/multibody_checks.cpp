// Validation experiments of the multibody engine (multibody_checks.hpp).
#include "flapsim/validation/multibody_checks.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "flapsim/multibody/dynamics.hpp"
#include "flapsim/multibody/energy.hpp"
#include "flapsim/multibody/integrator.hpp"
#include "flapsim/multibody/kinematics.hpp"
#include "flapsim/multibody/samples.hpp"

namespace flapsim::validation {

using namespace flapsim::multibody;

EnergyConvergence energy_convergence(const Model& m, const State& s0, double dt0, int levels,
                                     double duration) {
  EnergyConvergence r;
  Data d(m);
  Loads L(m);
  auto energy = [&](const State& s) {
    forward_kinematics(m, s.q, s.qd, d);
    return kinetic_energy(m, d) + potential_energy(m, s.q, d);
  };
  r.E0 = energy(s0);
  for (int lev = 0; lev < levels; ++lev) {
    const double dt = dt0 / std::pow(2.0, lev);
    State s = s0;
    Integrator integ(m);
    const bool last = lev == levels - 1;
    if (last) r.t.clear(), r.E.clear();
    double worst = 0.0;
    const long n = std::lround(duration / dt);
    for (long k = 0; k < n; ++k) {
      integ.step_rk4(m, {}, L, dt, s, d);
      const double E = energy(s);
      worst = std::max(worst, std::abs(E - r.E0));
      if (last && k % std::max(1L, n / 400) == 0) r.t.push_back(s.t), r.E.push_back(E);
    }
    r.dt.push_back(dt);
    r.max_error.push_back(worst);
  }
  for (int i = 0; i + 1 < levels; ++i)
    r.order.push_back(std::log2(r.max_error[i] / r.max_error[i + 1]));
  return r;
}

InverseCheck inverse_check(unsigned seed, int frames, int steps, double dt, int every, int states) {
  InverseCheck r;
  const Model m = samples::random_tree(seed, frames);
  Data d(m), d2(m);
  Loads L(m), none(m);
  State s(m);
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int c = 0; c < m.nq; ++c) s.q[c] = 0.5 * U(g);
  Integrator integ(m);
  for (int n = 0; n < steps; ++n) {
    for (int c = 0; c < m.nq; ++c) L.tau[c] = 0.5 * std::sin(3.0 * s.t + c);
    if (n % every == 0) {
      forward_dynamics_aba(m, s.q, s.qd, L, d2);
      rnea(m, s.q, s.qd, d2.qdd, none, d);  // τ = M q̈ + h − Q(model forces only)
      r.max_torque_error_rel =
          std::max(r.max_torque_error_rel, (d.tau - L.tau).norm() / L.tau.norm());
      ++r.trajectory_samples;
    }
    integ.step_rk4(m, {}, L, dt, s, d);
  }
  r.min_eigenvalue_rel = 1e300;
  for (int k = 0; k < states; ++k) {
    for (int c = 0; c < m.nq; ++c) s.q[c] = 2.0 * U(g), s.qd[c] = 2.0 * U(g);
    crba(m, s.q, d);
    r.max_asymmetry_rel =
        std::max(r.max_asymmetry_rel, (d.M - d.M.transpose()).norm() / d.M.norm());
    Eigen::SelfAdjointEigenSolver<MatX> es(d.M, Eigen::EigenvaluesOnly);
    r.min_eigenvalue_rel =
        std::min(r.min_eigenvalue_rel, es.eigenvalues().minCoeff() / es.eigenvalues().maxCoeff());
    const double quad = 0.5 * s.qd.dot(d.M * s.qd);
    forward_kinematics(m, s.q, s.qd, d);
    const double T = kinetic_energy(m, d);
    r.max_kinetic_error_rel = std::max(r.max_kinetic_error_rel, std::abs(quad - T) / T);
    ++r.random_states;
  }
  return r;
}

PendulumPeriod pendulum_period(double mass, double length, double radius, double amplitude,
                               double g, double dt) {
  const double Lc = 0.5 * length;
  const Mat3 Ic = samples::cylinder_inertia(mass, radius, length, 2);
  ModelBuilder b;
  const int f = b.add_frame("rod", -1, JointType::Ry, Vec3(0.3, -0.2, 0.1));
  b.set_body(f, mass, Vec3(0, 0, Lc), Ic);
  b.set_gravity(Vec3(0, 0, g));
  const Model m = b.build();
  Data d(m);
  Loads Ld(m);
  State s(m);
  s.q[0] = amplitude;
  Integrator integ(m);
  std::vector<double> crossings;
  const double T0 = 2 * kPi * std::sqrt((Ic(1, 1) + mass * Lc * Lc) / (mass * g * Lc));
  const long max_steps = std::lround(10 * T0 / dt);
  for (long k = 0; k < max_steps && crossings.size() < 3; ++k) {
    const State prev = s;
    integ.step_rk4(m, {}, Ld, dt, s, d);
    if (prev.q[0] > 0.0 && s.q[0] <= 0.0) {
      // Cubic Hermite interpolation of q on the step (values and rates at both ends), root by
      // Newton from the linear guess: O(dt⁴) accurate crossing time.
      const double q0 = prev.q[0], q1 = s.q[0], v0 = prev.qd[0] * dt, v1 = s.qd[0] * dt;
      double x = q0 / (q0 - q1);
      for (int it = 0; it < 20; ++it) {
        const double x2 = x * x, x3 = x2 * x;
        const double p = (2 * x3 - 3 * x2 + 1) * q0 + (x3 - 2 * x2 + x) * v0 +
                         (-2 * x3 + 3 * x2) * q1 + (x3 - x2) * v1;
        const double dp = (6 * x2 - 6 * x) * q0 + (3 * x2 - 4 * x + 1) * v0 +
                          (-6 * x2 + 6 * x) * q1 + (3 * x2 - 2 * x) * v1;
        x -= p / dp;
      }
      crossings.push_back(prev.t + x * dt);
    }
  }
  PendulumPeriod r;
  r.reference = T0 * (1 + amplitude * amplitude / 16);
  if (crossings.size() < 3) {  // no period found in 10 T0: report a 100 % error
    r.rel_error = 1.0;
    return r;
  }
  r.period = 0.5 * (crossings[2] - crossings[0]);
  r.rel_error = r.period / r.reference - 1.0;
  return r;
}

Precession torque_free_precession(double It, double Ia, double mass, double spin, double dt,
                                  double duration) {
  const Vec3 com(0.01, -0.02, 0.03);
  ModelBuilder b;
  int f = b.add_frame("tx", -1, JointType::Tx);
  f = b.add_frame("ty", f, JointType::Ty);
  f = b.add_frame("tz", f, JointType::Tz);
  f = b.add_frame("rz", f, JointType::Rz);
  f = b.add_frame("rx", f, JointType::Rx);
  const int body = b.add_frame("body", f, JointType::Ry);
  b.set_body(body, mass, com, Vec3(It, It, Ia).asDiagonal());
  b.set_gravity(Vec3::Zero());
  const Model m = b.build();
  Data d(m);
  Loads L(m);
  State s(m);
  s.q << 0.1, 0.2, -0.1, 0.3, 0.25, -0.1;
  s.qd.tail<3>() << 0.04 * spin, 0.03 * spin, spin;
  forward_kinematics(m, s.q, s.qd, d);
  s.qd.head<3>() = -point_velocity(d, body, com);  // CoM at rest (Tx Ty Tz along I axes)
  forward_kinematics(m, s.q, s.qd, d);
  const Vec3 H = d.Ic_I[body] * d.w_I[body];  // about the CoM
  const Vec3 h = H.normalized(), e1 = h.unitOrthogonal(), e2 = h.cross(e1);
  auto azimuth = [&] {
    const Vec3 a = d.R_I[body].col(2);
    return std::atan2(a.dot(e2), a.dot(e1));
  };
  Integrator integ(m);
  double phi = azimuth(), unwrapped = 0.0;
  const long n = std::lround(duration / dt);
  for (long k = 0; k < n; ++k) {
    integ.step_rk4(m, {}, L, dt, s, d);
    forward_kinematics(m, s.q, s.qd, d);
    const double p = azimuth();
    double dphi = p - phi;
    while (dphi > kPi) dphi -= 2 * kPi;
    while (dphi < -kPi) dphi += 2 * kPi;
    unwrapped += dphi;
    phi = p;
  }
  Precession r;
  r.rate = unwrapped / s.t;
  r.reference = H.norm() / It;
  r.rel_error = r.rate / r.reference - 1.0;
  return r;
}

bool passed(const EnergyConvergence& r, double min_order) {
  bool ok = !r.order.empty();
  for (double o : r.order) ok = ok && o >= min_order;
  return ok;
}

bool passed(const InverseCheck& r, double torque_tolerance, double energy_tolerance) {
  return r.max_torque_error_rel < torque_tolerance && r.max_kinetic_error_rel < energy_tolerance &&
         r.max_asymmetry_rel < kMassMatrixAsymmetryTolerance && r.min_eigenvalue_rel > 0.0;
}

bool passed(const PendulumPeriod& pendulum, const Precession& top, double tolerance) {
  return pendulum.period > 0.0 && std::abs(pendulum.rel_error) < tolerance &&
         std::abs(top.rel_error) < tolerance;
}

}  // namespace flapsim::validation
