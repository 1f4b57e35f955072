// Verification runs of the bird's multibody model (bird_checks.hpp).
#include "flapsim/validation/bird_checks.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "flapsim/bird/power.hpp"
#include "flapsim/control/period_average.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/multibody/energy.hpp"
#include "flapsim/multibody/kinematics.hpp"

namespace flapsim::validation {

using namespace flapsim::bird;

namespace mb = flapsim::multibody;

namespace {

// Σ m |v_c| and Σ (|c × m v_c| + |I_c ω|) over the massive frames (needs velocity kinematics).
void momentum_scales(const mb::Model& m, const mb::Data& d, double& lin, double& ang) {
  lin = ang = 0.0;
  for (std::size_t f = 0; f < m.frames.size(); ++f) {
    const double mass = m.frames[f].mass;
    if (mass <= 0.0) continue;
    const Vec3 vc = d.v_I[f] + d.w_I[f].cross(d.c_I[f] - d.p_I[f]);
    lin += mass * vc.norm();
    ang += (d.c_I[f].cross(mass * vc)).norm() + (d.Ic_I[f] * d.w_I[f]).norm();
  }
}

Eigen::Matrix<double, 6, 1> momentum(const mb::Model& m, const VecX& q, const VecX& qd,
                                     mb::Data& d) {
  mb::forward_kinematics(m, q, qd, d);
  Eigen::Matrix<double, 6, 1> h;
  h.head<3>() = mb::linear_momentum(m, d);
  h.tail<3>() = mb::angular_momentum(m, d, Vec3::Zero());
  return h;
}

// 2D distance between segments ab and cd (0 if they intersect).
double segment_distance_2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.x() * v.y() - u.y() * v.x();
  };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0.0;
  auto point_seg = [](const Eigen::Vector2d& p, const Eigen::Vector2d& s0,
                      const Eigen::Vector2d& s1) {
    const Eigen::Vector2d u = s1 - s0;
    const double t = std::clamp((p - s0).dot(u) / u.squaredNorm(), 0.0, 1.0);
    return (p - (s0 + t * u)).norm();
  };
  return std::min({point_seg(a, c, d), point_seg(b, c, d), point_seg(c, a, b), point_seg(d, a, b)});
}

}  // namespace

MomentumReport momentum_check(const AnatomySpec& a, const GaitParams& gp, bool feathers,
                              int periods, int steps_per_period) {
  FLAPSIM_CHECK(periods > 0 && steps_per_period > 0, "momentum_check: bad step counts");
  BirdSpec spec;
  spec.anatomy = a;
  spec.body_role.fill(mb::Role::Free);
  spec.gravity_I = Vec3::Zero();
  spec.feathers = feathers;
  const Bird b = build_bird(spec);
  const mb::Model& m = b.model;
  const Gait gait(gp);
  const mb::PrescribedMotion motion = gait_motion(b, gait, gait);
  mb::State s(m);
  VecX qdd = VecX::Zero(m.nq);
  motion(0.0, s.q, s.qd, qdd);
  settle_feathers(b, s);
  mb::Data d(m);
  // Body velocities that make the total momentum zero: h = A qd_body + h_wings (linear in qd).
  VecX qd = s.qd;
  for (int c : m.massless) qd[c] = 0.0;
  for (int k = 0; k < 6; ++k) qd[b.body_coord[k]] = 0.0;
  const Eigen::Matrix<double, 6, 1> h_w = momentum(m, s.q, qd, d);
  Eigen::Matrix<double, 6, 6> A;
  for (int k = 0; k < 6; ++k) {
    VecX e = VecX::Zero(m.nq);
    e[b.body_coord[k]] = 1.0;
    A.col(k) = momentum(m, s.q, e, d);
  }
  const Eigen::Matrix<double, 6, 1> x = A.partialPivLu().solve(-h_w);
  for (int k = 0; k < 6; ++k) s.qd[b.body_coord[k]] = x[k];

  mb::Integrator integ(m);
  mb::Loads loads(m);
  integ.evaluate(m, motion, loads, s, d);
  MomentumReport r;
  r.nq = m.nq;
  const Eigen::Matrix<double, 6, 1> h0 = momentum(m, s.q, s.qd, d);
  const Vec3 c0 = mb::center_of_mass(m, d);
  const Vec3 x0(s.q[b.body_coord[0]], s.q[b.body_coord[1]], s.q[b.body_coord[2]]);
  const double T = 1.0 / gp.f, dt = T / steps_per_period;
  const long n = static_cast<long>(periods) * steps_per_period;
  for (long i = 0; i <= n; ++i) {
    if (i > 0) integ.step_rk4(m, motion, loads, dt, s, d);
    const Eigen::Matrix<double, 6, 1> h = momentum(m, s.q, s.qd, d);
    double lin, ang;
    momentum_scales(m, d, lin, ang);
    r.linear_scale = std::max(r.linear_scale, lin);
    r.angular_scale = std::max(r.angular_scale, ang);
    r.max_linear = std::max(r.max_linear, (h - h0).head<3>().norm());
    r.max_angular = std::max(r.max_angular, (h - h0).tail<3>().norm());
    r.com_drift = std::max(r.com_drift, (mb::center_of_mass(m, d) - c0).norm());
    const Vec3 xb(s.q[b.body_coord[0]], s.q[b.body_coord[1]], s.q[b.body_coord[2]]);
    r.body_travel = std::max(r.body_travel, (xb - x0).norm());
    if (!std::isfinite(h.norm())) throw RunError(i, "momentum", "non-finite momentum");
  }
  r.steps = n;
  return r;
}

SpreadReport feather_spread_check(const AnatomySpec& a, const GaitParams& gp, int periods,
                                  int steps_per_period) {
  FLAPSIM_CHECK(periods > 0 && steps_per_period > 0, "feather_spread_check: bad step counts");
  BirdSpec spec;
  spec.anatomy = a;
  spec.gravity_I = Vec3::Zero();
  spec.feathers = true;
  const Bird b = build_bird(spec);
  const mb::Model& m = b.model;
  const Gait gait(gp);
  const mb::PrescribedMotion motion = gait_motion(b, gait, gait);
  mb::State s(m);
  VecX qdd = VecX::Zero(m.nq);
  motion(0.0, s.q, s.qd, qdd);
  SpreadReport r;
  r.settle_rate = settle_feathers(b, s);
  const VecX q_start = s.q;
  mb::Integrator integ(m);
  mb::Loads loads(m);
  mb::Data d(m);
  integ.evaluate(m, motion, loads, s, d);
  r.min_angle.fill(1e300);
  r.min_tip_order.fill(1e300);
  r.max_angle.fill(-1e300);
  r.min_shaft_distance = 1e300;
  const double dt = 1.0 / (gp.f * steps_per_period);
  const long n = static_cast<long>(periods) * steps_per_period;
  for (long i = 0; i <= n; ++i) {
    if (i > 0) integ.step_rk4(m, motion, loads, dt, s, d);
    mb::forward_kinematics(m, s.q, d);
    if (i < n - steps_per_period) continue;  // measure over the last period
    for (int side = 0; side < 2; ++side) {
      const WingIndex& w = b.wing[side];
      for (int k = 0; k + 1 < kFeathers; ++k) {
        const FeatherIndex &fo = w.feather[k], &fi = w.feather[k + 1];  // outer, inner
        const Vec3 ro = feather_root(b, d, side, k), to = feather_tip(b, d, side, k);
        const Vec3 ri = feather_root(b, d, side, k + 1), ti = feather_tip(b, d, side, k + 1);
        const Vec3 n_I = (d.R_I[fo.bone_frame].col(2) + d.R_I[fi.bone_frame].col(2)).normalized();
        const Vec3 dout = (to - ro).normalized(), din = (ti - ri).normalized();
        const double ang = std::atan2(-din.cross(dout).dot(n_I), din.dot(dout));
        r.min_angle[k] = std::min(r.min_angle[k], ang);
        r.min_tip_order[k] = std::min(r.min_tip_order[k], (to - ti).dot((ro - ri).normalized()));
        r.max_angle[k] = std::max(r.max_angle[k], ang);
        const Vec3 e1 = (to - ro - (to - ro).dot(n_I) * n_I).normalized(), e2 = n_I.cross(e1);
        auto p2 = [&](const Vec3& x) { return Eigen::Vector2d(x.dot(e1), x.dot(e2)); };
        r.min_shaft_distance =
            std::min(r.min_shaft_distance, segment_distance_2d(p2(ro), p2(to), p2(ri), p2(ti)));
      }
      const Vec3 hand_axis = d.R_I[w.hand] * Vec3(0.0, w.sign_y, 0.0);
      const Vec3 p3 = (feather_tip(b, d, side, kP3) - feather_root(b, d, side, kP3)).normalized();
      r.max_p3_misalignment = std::max(r.max_p3_misalignment,
                                       std::atan2(p3.cross(hand_axis).norm(), p3.dot(hand_axis)));
      for (int k = 0; k < kFeathers; ++k) {
        const FeatherIndex& f = w.feather[k];
        if (f.camber_coord < 0) continue;
        r.max_camber = std::max(r.max_camber, std::abs(s.q[f.camber_coord]));
        r.max_spread_change =
            std::max(r.max_spread_change, std::abs(s.q[f.spread_coord] - q_start[f.spread_coord]));
      }
    }
  }
  r.steps = n;
  return r;
}

PowerBalanceReport power_balance_check(const AnatomySpec& a, const GaitParams& gp, int periods,
                                       int steps_per_period) {
  FLAPSIM_CHECK(periods > 0 && steps_per_period > 0, "power_balance_check: bad step counts");
  BirdSpec spec;
  spec.anatomy = a;
  spec.gravity_I = Vec3::Zero();
  spec.feathers = true;
  const Bird b = build_bird(spec);
  const mb::Model& m = b.model;
  const Gait gait(gp);
  const mb::PrescribedMotion motion = gait_motion(b, gait, gait);
  mb::State s(m);
  VecX qdd = VecX::Zero(m.nq);
  motion(0.0, s.q, s.qd, qdd);
  settle_feathers(b, s);
  mb::Integrator integ(m);
  mb::Loads loads(m);
  mb::Data d(m);
  const double T = 1.0 / gp.f, dt = T / steps_per_period;
  control::PeriodAverage avg(T);  // eq. 7 of (joint power, feather dissipation)
  PowerBalanceReport r;
  const long n = static_cast<long>(periods) * steps_per_period;
  for (long i = 0; i <= n; ++i) {
    if (i > 0) integ.step_rk4(m, motion, loads, dt, s, d);
    integ.evaluate(m, motion, loads, s, d);
    const double p = mechanical_power(b, s.q, s.qd, d.tau);
    VecX f(2);
    f << p, feather_dissipation(b, d.rate);
    avg.push(s.t, f);
    if (i >= n - steps_per_period) r.P_max = std::max(r.P_max, std::abs(p));
  }
  const VecX mean = avg.mean();
  r.P_mean = mean[0];
  r.P_diss_mean = mean[1];
  r.steps = n;
  return r;
}

bool passed(const MomentumReport& r, double tolerance) {
  return r.rel_linear() < tolerance && r.rel_angular() < tolerance && r.body_travel > 1e-4;
}

bool passed(const SpreadReport& r) {
  bool ordered = true;
  for (double d : r.min_tip_order) ordered = ordered && d > 0.0;
  return ordered && r.min_shaft_distance > 0.0 && r.max_p3_misalignment < 1e-12;
}

}  // namespace flapsim::validation
