// multibody: energy and momentum (see energy.hpp).
#include "flapsim/multibody/energy.hpp"

#include "flapsim/multibody/kinematics.hpp"

namespace flapsim::multibody {
namespace {
inline Vec3 com_velocity(const Data& d, int i) {
  return d.v_I[i] + d.w_I[i].cross(d.c_I[i] - d.p_I[i]);
}
}  // namespace

double kinetic_energy(const Model& m, const Data& d) {
  double T = 0.0;
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const double mass = m.frames[i].mass;
    if (mass <= 0.0) continue;
    const Vec3 vc = com_velocity(d, static_cast<int>(i));
    T += 0.5 * mass * vc.squaredNorm() + 0.5 * d.w_I[i].dot(d.Ic_I[i] * d.w_I[i]);
  }
  return T;
}

double potential_energy(const Model& m, const VecX& q, const Data& d) {
  double V = 0.0;
  for (std::size_t i = 0; i < m.frames.size(); ++i)
    if (m.frames[i].mass > 0.0) V -= m.frames[i].mass * m.gravity_I.dot(d.c_I[i]);
  for (int c = 0; c < m.nq; ++c) {
    const Coordinate& co = m.coords[c];
    if (co.K == 0.0) continue;
    const double rest = co.rest_ref >= 0 ? co.q_rest + co.rest_gain * q[co.rest_ref] : co.q_rest;
    V += 0.5 * co.K * (q[c] - rest) * (q[c] - rest);
  }
  for (const PointSpring& s : m.springs) {
    const double L =
        (point_position(d, s.frame_b, s.p_b) - point_position(d, s.frame_a, s.p_a)).norm();
    V += 0.5 * s.K * (L - s.L0) * (L - s.L0);
  }
  return V;
}

Vec3 linear_momentum(const Model& m, const Data& d) {
  Vec3 P = Vec3::Zero();
  for (std::size_t i = 0; i < m.frames.size(); ++i)
    if (m.frames[i].mass > 0.0) P += m.frames[i].mass * com_velocity(d, static_cast<int>(i));
  return P;
}

Vec3 angular_momentum(const Model& m, const Data& d, const Vec3& x_I) {
  Vec3 H = Vec3::Zero();
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const double mass = m.frames[i].mass;
    if (mass <= 0.0) continue;
    const Vec3 vc = com_velocity(d, static_cast<int>(i));
    H += (d.c_I[i] - x_I).cross(mass * vc) + d.Ic_I[i] * d.w_I[i];
  }
  return H;
}

Vec3 center_of_mass(const Model& m, const Data& d) {
  Vec3 s = Vec3::Zero();
  double mt = 0.0;
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    s += m.frames[i].mass * d.c_I[i];
    mt += m.frames[i].mass;
  }
  return mt > 0.0 ? Vec3(s / mt) : Vec3::Zero();
}

}  // namespace flapsim::multibody
