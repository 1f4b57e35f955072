// bird: gait (eq. 6) with smooth parameter transitions (see gait.hpp).
#include "flapsim/bird/gait.hpp"

#include <cmath>
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"

namespace flapsim::bird {

const char* wing_joint_name(int j) {
  static const char* names[kWingJoints] = {"sY", "sX", "sZ", "eZ", "wY", "wZ"};
  FLAPSIM_CHECK(j >= 0 && j < kWingJoints, "wing joint index out of range");
  return names[j];
}

double smoothstep5(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}
double smoothstep5_d(double x) {
  if (x <= 0.0 || x >= 1.0) return 0.0;
  const double u = x * (1.0 - x);
  return 30.0 * u * u;
}
double smoothstep5_dd(double x) {
  if (x <= 0.0 || x >= 1.0) return 0.0;
  return 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x);
}
double smoothstep5_integral(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return x - 0.5;
  const double x2 = x * x;
  return x2 * x2 * (2.5 + x * (-3.0 + x));
}

Harmonics harmonics(const GaitParams& p, const GaitRelations& rel) {
  Harmonics h;
  h.q0[kShoulderY] = p.q0_sY;
  h.A[kShoulderY] = p.A_sY;
  h.q0[kShoulderX] = rel.q0_sX;
  h.A[kShoulderX] = p.A_sX;
  h.q0[kShoulderZ] = p.q0_sZ;
  h.A[kShoulderZ] = rel.A_sZ_per_A_sX * p.A_sX;
  h.q0[kElbowZ] = rel.q0_eZ_per_A_sX * p.A_sX;
  h.A[kElbowZ] = rel.A_eZ_per_A_sX * p.A_sX;
  h.q0[kWristY] = rel.q0_wY;
  h.A[kWristY] = rel.A_wY_per_A_sX * p.A_sX;
  for (int j = 0; j < 5; ++j) h.phase[j] = rel.phase[j];
  // Parallelism q_wZ = −q_eZ (section 4.1): −(q0 + A sin(x + φ)) = −q0 + A sin(x + φ − π).
  h.q0[kWristZ] = -h.q0[kElbowZ];
  h.A[kWristZ] = h.A[kElbowZ];
  h.phase[kWristZ] = h.phase[kElbowZ] - kPi;
  return h;
}

namespace {
std::array<double, 5> pack(const GaitParams& p) {
  return {p.q0_sY, p.A_sY, p.A_sX, p.q0_sZ, 2.0 * kPi * p.f};
}
GaitParams unpack(const std::array<double, 5>& a) {
  return {a[0], a[1], a[2], a[3], a[4] / (2.0 * kPi)};
}
}  // namespace

Gait::Gait(const GaitParams& initial, const GaitRelations& rel, double blend_time, double t0)
    : rel_(rel), Tb_(blend_time), target_(initial), last_event_t_(t0), valid_from_(t0) {
  FLAPSIM_CHECK(blend_time > 0.0,
                "gait blend time must be positive, got " + std::to_string(blend_time));
  FLAPSIM_CHECK(initial.f > 0.0, "flapping frequency must be positive");
  base_ = pack(initial);
  // Phase origin: φ(t0) = ω t0 as if the frequency had always been ω (so φ = ω t for t0 = 0).
  phi_c0_ = 0.0;
  phi_c1_ = base_[4];
}

void Gait::set_target(double t, const GaitParams& target) {
  FLAPSIM_CHECK(t >= last_event_t_, "gait targets must be set in time order");
  FLAPSIM_CHECK(target.f > 0.0, "flapping frequency must be positive");
  // Merge finished transitions into the base values (their smooth step is 1 from then on).
  std::vector<Event> keep;
  for (const Event& e : events_) {
    if (e.t + Tb_ <= t) {
      for (int i = 0; i < kN; ++i) base_[i] += e.delta[i];
      // Phase contribution of a finished frequency step: Δω (t − t_k − T_b/2).
      phi_c1_ += e.delta[4];
      phi_c0_ -= e.delta[4] * (e.t + 0.5 * Tb_);
      valid_from_ = std::max(valid_from_, e.t + Tb_);
    } else {
      keep.push_back(e);
    }
  }
  events_ = std::move(keep);
  const std::array<double, kN> old = pack(target_), now = pack(target);
  Event e{t, {}};
  bool any = false;
  for (int i = 0; i < kN; ++i) {
    e.delta[i] = now[i] - old[i];
    any = any || e.delta[i] != 0.0;
  }
  if (any) events_.push_back(e);
  target_ = target;
  last_event_t_ = t;
}

void Gait::params(double t, GaitParams& p, GaitParams& pd, GaitParams& pdd) const {
  FLAPSIM_CHECK(t >= valid_from_ - 1e-12,
                "gait evaluated at t = " + std::to_string(t) + " s before its valid range");
  std::array<double, kN> v = base_, vd{}, vdd{};
  for (const Event& e : events_) {
    const double x = (t - e.t) / Tb_;
    const double s = smoothstep5(x), sd = smoothstep5_d(x) / Tb_,
                 sdd = smoothstep5_dd(x) / (Tb_ * Tb_);
    for (int i = 0; i < kN; ++i) {
      v[i] += e.delta[i] * s;
      vd[i] += e.delta[i] * sd;
      vdd[i] += e.delta[i] * sdd;
    }
  }
  p = unpack(v);
  pd = unpack(vd);
  pdd = unpack(vdd);
}

GaitParams Gait::params(double t) const {
  GaitParams p, pd, pdd;
  params(t, p, pd, pdd);
  return p;
}

void Gait::phase(double t, double& phi, double& phid, double& phidd) const {
  phi = phi_c0_ + phi_c1_ * t;
  phid = phi_c1_;
  phidd = 0.0;
  for (const Event& e : events_) {
    const double x = (t - e.t) / Tb_;
    phi += e.delta[4] * Tb_ * smoothstep5_integral(x);
    phid += e.delta[4] * smoothstep5(x);
    phidd += e.delta[4] * smoothstep5_d(x) / Tb_;
  }
}

WingMotion Gait::motion(double t) const {
  GaitParams p, pd, pdd;
  params(t, p, pd, pdd);
  double phi, phid, phidd;
  phase(t, phi, phid, phidd);
  // The dependent parameters are linear in the independent ones, so their derivatives follow
  // from the same relations with the constant offsets (q0_sX, q0_wY) removed.
  const Harmonics h = harmonics(p, rel_);
  GaitRelations rel0 = rel_;
  rel0.q0_sX = 0.0;
  rel0.q0_wY = 0.0;
  const Harmonics hd = harmonics(pd, rel0), hdd = harmonics(pdd, rel0);
  WingMotion m;
  for (int j = 0; j < kWingJoints; ++j) {
    const double x = phi + h.phase[j];
    const double s = std::sin(x), c = std::cos(x);
    // q = q0 + A sin(φ + φ0)                                                        (eq. 6)
    m.q[j] = h.q0[j] + h.A[j] * s;
    m.qd[j] = hd.q0[j] + hd.A[j] * s + h.A[j] * c * phid;
    m.qdd[j] = hdd.q0[j] + hdd.A[j] * s + 2.0 * hd.A[j] * c * phid - h.A[j] * s * phid * phid +
               h.A[j] * c * phidd;
  }
  return m;
}

}  // namespace flapsim::bird
