// Closed-form cases: physical pendulum period, torque-free axisymmetric body precession.
#include <gtest/gtest.h>

#include "test_util.hpp"

using namespace flapsim;
using namespace flapsim::multibody;

// Physical pendulum (rod, pivot at one end, gravity +Z): small-oscillation period
// T = 2π √((I_c + m L²)/(m g L)) (1 + θ0²/16 + O(θ0⁴)); with θ0 = 1e-3 the O(θ0⁴) term is 4e-15.
// Period from successive downward zero crossings of q, located by cubic Hermite interpolation
// (error O(dt⁴) ~ 1e-12 s at dt = 1e-3 s). RK4 phase error ~ (ω dt)⁴/120 per radian ~ 3e-12.
// Tolerance 1e-6 relative (the requirement), expected agreement ~1e-10.
TEST(MultibodyAnalytic, PhysicalPendulumPeriod) {
  const double m_ = 2.0, L = 0.5, g = 9.81, theta0 = 1e-3;
  const Mat3 Ic = samples::cylinder_inertia(m_, 0.03, 2 * L, 2);
  ModelBuilder b;
  const int f = b.add_frame("rod", -1, JointType::Ry, Vec3(0.3, -0.2, 0.1));
  b.set_body(f, m_, Vec3(0, 0, L), Ic);
  b.set_gravity(Vec3(0, 0, g));
  const Model m = b.build();
  Data d(m);
  Loads Ld(m);
  State s(m);
  s.q[0] = theta0;
  Integrator integ(m);
  const double dt = 1e-3;
  std::vector<double> crossings;
  while (crossings.size() < 3) {
    const State prev = s;
    integ.step_rk4(m, {}, Ld, dt, s, d);
    if (prev.q[0] > 0.0 && s.q[0] <= 0.0) {
      // Hermite cubic on [0, dt]: find the root by Newton from the linear guess.
      const double q0 = prev.q[0], q1 = s.q[0], v0 = prev.qd[0] * dt, v1 = s.qd[0] * dt;
      double x = q0 / (q0 - q1);
      for (int it = 0; it < 20; ++it) {
        const double h00 = 2 * x * x * x - 3 * x * x + 1, h10 = x * x * x - 2 * x * x + x;
        const double h01 = -2 * x * x * x + 3 * x * x, h11 = x * x * x - x * x;
        const double p = h00 * q0 + h10 * v0 + h01 * q1 + h11 * v1;
        const double dp = (6 * x * x - 6 * x) * q0 + (3 * x * x - 4 * x + 1) * v0 +
                          (-6 * x * x + 6 * x) * q1 + (3 * x * x - 2 * x) * v1;
        x -= p / dp;
      }
      crossings.push_back(prev.t + x * dt);
    }
  }
  const double T_num = 0.5 * (crossings[2] - crossings[0]);
  const double I_pivot = Ic(1, 1) + m_ * L * L;
  const double T_ref = 2 * kPi * std::sqrt(I_pivot / (m_ * g * L)) * (1 + theta0 * theta0 / 16);
  RecordProperty("period_rel_err", samples::sci(T_num / T_ref - 1.0));
  EXPECT_NEAR(T_num / T_ref, 1.0, 1e-6);
}

// Torque-free axisymmetric body (transverse inertia It, axial Ia) floating on Tx Ty Tz Rz Rx Ry,
// CoM off the frame origin and at rest: its symmetry axis precesses about the angular momentum
// H_c at the constant rate |H_c| / It. Measured from the axis' azimuth about H_c over 2 s
// (RK4 dt = 1e-3 s, ω dt ≈ 1e-2: phase error ~1e-10). Tolerance 1e-6 relative.
TEST(MultibodyAnalytic, TorqueFreeAxisymmetricPrecessionRate) {
  const double It = 0.02, Ia = 0.035, mass = 1.3;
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
  s.qd.tail<3>() << 0.4, 0.3, 9.0;
  // Translational rates that put the CoM at rest.
  forward_kinematics(m, s.q, s.qd, d);
  s.qd.head<3>() = -point_velocity(d, body, com);  // Tx Ty Tz axes are the inertial axes
  forward_kinematics(m, s.q, s.qd, d);
  ASSERT_LT(point_velocity(d, body, com).norm(), 1e-14);
  const Vec3 H = d.Ic_I[body] * d.w_I[body];
  const Vec3 h = H.normalized();
  const Vec3 e1 = h.unitOrthogonal(), e2 = h.cross(e1);
  auto azimuth = [&] {
    const Vec3 a = d.R_I[body].col(2);
    return std::atan2(a.dot(e2), a.dot(e1));
  };
  Integrator integ(m);
  double phi = azimuth(), unwrapped = 0.0;
  const double dt = 1e-3, T = 2.0;
  for (int k = 0; k < static_cast<int>(T / dt + 0.5); ++k) {
    integ.step_rk4(m, {}, L, dt, s, d);
    forward_kinematics(m, s.q, s.qd, d);
    const double p = azimuth();
    double dphi = p - phi;
    while (dphi > kPi) dphi -= 2 * kPi;
    while (dphi < -kPi) dphi += 2 * kPi;
    unwrapped += dphi;
    phi = p;
  }
  const double rate = unwrapped / s.t, ref = H.norm() / It;
  RecordProperty("precession_rel_err", samples::sci(rate / ref - 1.0));
  EXPECT_NEAR(rate / ref, 1.0, 1e-6) << "rate " << rate << " ref " << ref;
  EXPECT_GT(std::abs(unwrapped), 2 * kPi);  // several turns
}
