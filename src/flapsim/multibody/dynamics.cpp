// multibody: inverse dynamics (RNEA), mass matrix (CRBA), articulated-body forward dynamics
// and hybrid dynamics (see dynamics.hpp for the formulation). Inertial components throughout.
#include "flapsim/multibody/dynamics.hpp"

#include <cmath>
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/multibody/kinematics.hpp"

namespace flapsim::multibody {
namespace {

using Vec6 = Data::Vec6;
using Mat6 = Data::Mat6;

inline Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

// Forward pass of velocities and accelerations fused with the Newton–Euler equations of each
// body, then the backward pass: d.f_I[i], d.n_I[i] are the force (N) and moment about the frame
// origin (N·m) that the parent joint must transmit to frame i's subtree for the motion, given
// the applied loads already in d.fext_I / d.next_I. inertial = false skips the motion terms.
void newton_euler(const Model& m, const VecX& qd, const VecX& qdd, bool inertial, Data& d) {
  const int n = static_cast<int>(m.frames.size());
  for (int i = 0; i < n; ++i) {
    const Frame& fr = m.frames[i];
    Vec3 F = Vec3::Zero(), N = Vec3::Zero();
    // Massless subtrees carry no inertial forces: their motion is not needed (and their frames'
    // velocities and accelerations are left as they were).
    if (inertial && m.subtree_mass[i] > 0.0) {
      Vec3 w = Vec3::Zero(), v = Vec3::Zero(), dw = Vec3::Zero(), a = Vec3::Zero();
      if (fr.parent >= 0) {
        const int p = fr.parent;
        w = d.w_I[p];
        const Vec3 r = d.p_I[i] - d.p_I[p];
        const Vec3 wr = w.cross(r);
        v = d.v_I[p] + wr;
        dw = d.dw_I[p];
        a = d.a_I[p] + dw.cross(r) + w.cross(wr);
      }
      if (fr.coord >= 0) {
        const Vec3& e = d.axis_I[i];
        const double qdi = qd[fr.coord], qddi = qdd[fr.coord];
        const Vec3 we = w.cross(e);
        if (is_rotation(fr.joint)) {
          dw += we * qdi + e * qddi;
          w += e * qdi;
        } else {
          a += 2.0 * we * qdi + e * qddi;
          v += e * qdi;
        }
      }
      d.w_I[i] = w;
      d.v_I[i] = v;
      d.dw_I[i] = dw;
      d.a_I[i] = a;
      if (fr.mass > 0.0) {
        const Vec3 rc = d.c_I[i] - d.p_I[i];
        const Vec3 ac = a + dw.cross(rc) + w.cross(w.cross(rc));
        F = fr.mass * ac;
        const Mat3& Ic = d.Ic_I[i];
        N = Ic * dw + w.cross(Ic * w) + rc.cross(F);
      }
    }
    d.f_I[i] = F - d.fext_I[i];
    d.n_I[i] = N - d.next_I[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    const int p = m.frames[i].parent;
    if (p < 0) continue;
    d.f_I[p] += d.f_I[i];
    d.n_I[p] += d.n_I[i] + (d.p_I[i] - d.p_I[p]).cross(d.f_I[i]);
  }
}

// Projection of the transmitted wrench on the joint axis: the generalised force at coordinate c.
inline double joint_projection(const Model& m, const Data& d, int c) {
  const int i = m.coords[c].frame;
  return is_rotation(m.coords[c].type) ? d.axis_I[i].dot(d.n_I[i]) : d.axis_I[i].dot(d.f_I[i]);
}

inline void add_load(Data& d, int frame, const Vec3& x_I, const Vec3& f_I) {
  d.fext_I[frame] += f_I;
  d.next_I[frame] += (x_I - d.p_I[frame]).cross(f_I);
}

inline double rest_value(const Model& m, int i, const VecX& q) {
  const Coordinate& c = m.coords[i];
  return c.rest_ref >= 0 ? c.q_rest + c.rest_gain * q[c.rest_ref] : c.q_rest;
}

}  // namespace

double joint_spring_force(const Model& m, int i, const VecX& q, double qd_i) {
  const Coordinate& c = m.coords[i];
  return -c.K * (q[i] - rest_value(m, i, q)) - c.C * qd_i;
}

void accumulate_frame_loads(const Model& m, const Loads& loads, Data& d) {
  const int n = static_cast<int>(m.frames.size());
  for (int i = 0; i < n; ++i) {
    const double mass = m.frames[i].mass;
    if (mass > 0.0) {
      d.fext_I[i] = mass * m.gravity_I;
      d.next_I[i] = (d.c_I[i] - d.p_I[i]).cross(d.fext_I[i]);
    } else {
      d.fext_I[i].setZero();
      d.next_I[i].setZero();
    }
  }
  for (const PointSpring& s : m.springs) {
    const Vec3 xa = point_position(d, s.frame_a, s.p_a);
    const Vec3 xb = point_position(d, s.frame_b, s.p_b);
    const Vec3 dx = xb - xa;
    Vec3 Fa;  // force on point a, towards b when stretched
    if (s.L0 == 0.0) {
      Fa = s.K * dx;
    } else {
      const double L = dx.norm();
      Fa = L > 0.0 ? Vec3(s.K * (L - s.L0) / L * dx) : Vec3::Zero();
    }
    add_load(d, s.frame_a, xa, Fa);
    add_load(d, s.frame_b, xb, -Fa);
  }
  const int nf = static_cast<int>(m.frames.size());
  for (const PointLoad& pl : loads.points) {
    FLAPSIM_CHECK(pl.frame >= 0 && pl.frame < nf, "Loads: frame index out of range");
    add_load(d, pl.frame, point_position(d, pl.frame, pl.p_frame), pl.f_I);
    d.next_I[pl.frame] += pl.m_I;
  }
}

void rnea(const Model& m, const VecX& q, const VecX& qd, const VecX& qdd, const Loads& loads,
          Data& d) {
  FLAPSIM_CHECK(qdd.size() == m.nq && loads.tau.size() == m.nq, "rnea: wrong sizes");
  forward_kinematics(m, q, d);
  FLAPSIM_CHECK(qd.size() == m.nq, "rnea: qd has the wrong size");
  accumulate_frame_loads(m, loads, d);
  newton_euler(m, qd, qdd, true, d);
  for (int c = 0; c < m.nq; ++c)
    d.tau[c] = joint_projection(m, d, c) - loads.tau[c] - joint_spring_force(m, c, q, qd[c]);
}

void bias_forces(const Model& m, const VecX& q, const VecX& qd, Data& d) {
  forward_kinematics(m, q, d);
  FLAPSIM_CHECK(qd.size() == m.nq, "bias_forces: qd has the wrong size");
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    d.fext_I[i].setZero();
    d.next_I[i].setZero();
  }
  d.qdd_tmp.setZero();
  newton_euler(m, qd, d.qdd_tmp, true, d);
  for (int c = 0; c < m.nq; ++c) d.tau[c] = joint_projection(m, d, c);
}

void applied_forces(const Model& m, const VecX& q, const VecX& qd, const Loads& loads, Data& d) {
  FLAPSIM_CHECK(loads.tau.size() == m.nq, "applied_forces: loads.tau has the wrong size");
  forward_kinematics(m, q, qd, d);
  accumulate_frame_loads(m, loads, d);
  newton_euler(m, qd, qd, false, d);
  for (int c = 0; c < m.nq; ++c)
    d.q_applied[c] = -joint_projection(m, d, c) + loads.tau[c] + joint_spring_force(m, c, q, qd[c]);
}

namespace {
// CRBA; with free_only, only the entries with a Free row or column (what hybrid dynamics needs:
// M_ff and M_df) are computed, the others keep their previous values.
void crba_impl(const Model& m, Data& d, bool free_only) {
  const int n = static_cast<int>(m.frames.size());
  const Vec3 O = d.p_ref;
  for (int i = 0; i < n; ++i) {
    const double mass = m.frames[i].mass;
    if (mass > 0.0) {
      const Vec3 r = d.c_I[i] - O;
      d.cm[i] = mass;
      d.ch[i] = mass * r;
      d.cI[i] = d.Ic_I[i] + mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    } else {
      d.cm[i] = 0.0;
      d.ch[i].setZero();
      d.cI[i].setZero();
    }
  }
  for (int i = n - 1; i >= 0; --i) {
    const int p = m.frames[i].parent;
    if (p < 0 || m.subtree_mass[i] == 0.0) continue;
    d.cm[p] += d.cm[i];
    d.ch[p] += d.ch[i];
    d.cI[p] += d.cI[i];
  }
  // Entries of M are written for ancestor pairs of massive subtrees only; the others are
  // structurally zero and stay at the zero Data was created with.
  for (int i = 0; i < n; ++i) {
    const int c = m.frames[i].coord;
    if (c < 0 || m.subtree_mass[i] == 0.0) continue;
    // Motion subspace of joint i about O: rotation (e, e x (O - p_i)), translation (0, e).
    const bool rot = is_rotation(m.frames[i].joint);
    const Vec3& e = d.axis_I[i];
    const Vec3 sw = rot ? e : Vec3::Zero();
    const Vec3 sv = rot ? Vec3(e.cross(O - d.p_I[i])) : e;
    // Composite momentum for a unit rate: H_O = Ī ω + h × v, L = m v − h × ω.
    const Vec3 H = d.cI[i] * sw + d.ch[i].cross(sv);
    const Vec3 L = d.cm[i] * sv - d.ch[i].cross(sw);
    const bool row_free = m.coords[c].role == Role::Free;
    for (int j = i; j >= 0; j = m.frames[j].parent) {
      const int cj = m.frames[j].coord;
      if (cj < 0) continue;
      if (free_only && !row_free && m.coords[cj].role != Role::Free) continue;
      const Vec3& ej = d.axis_I[j];
      double mij;
      if (is_rotation(m.frames[j].joint))
        mij = ej.dot(H) + ej.cross(O - d.p_I[j]).dot(L);
      else
        mij = ej.dot(L);
      d.M(c, cj) = mij;
      d.M(cj, c) = mij;
    }
  }
}

}  // namespace

void crba_after_kinematics(const Model& m, Data& d) { crba_impl(m, d, false); }

void crba(const Model& m, const VecX& q, Data& d) {
  forward_kinematics(m, q, d);
  crba_after_kinematics(m, d);
}

void forward_dynamics_aba(const Model& m, const VecX& q, const VecX& qd, const Loads& loads,
                          Data& d) {
  FLAPSIM_CHECK(loads.tau.size() == m.nq, "forward_dynamics_aba: loads.tau has the wrong size");
  forward_kinematics(m, q, qd, d);
  accumulate_frame_loads(m, loads, d);
  const int n = static_cast<int>(m.frames.size());
  const Vec3 O = d.p_ref;
  auto crm = [](const Vec6& V, const Vec6& X) {  // V x X (motion)
    Vec6 r;
    r.head<3>() = V.head<3>().cross(X.head<3>());
    r.tail<3>() = V.head<3>().cross(X.tail<3>()) + V.tail<3>().cross(X.head<3>());
    return r;
  };
  auto crf = [](const Vec6& V, const Vec6& F) {  // V x* F (force)
    Vec6 r;
    r.head<3>() = V.head<3>().cross(F.head<3>()) + V.tail<3>().cross(F.tail<3>());
    r.tail<3>() = V.head<3>().cross(F.tail<3>());
    return r;
  };
  // Pass 1: spatial velocities about O, velocity-product accelerations, rigid-body inertias.
  for (int i = 0; i < n; ++i) {
    const Frame& fr = m.frames[i];
    Vec6 Vp = fr.parent >= 0 ? d.aba_V[fr.parent] : Vec6::Zero();
    Vec6 S = Vec6::Zero();
    if (fr.coord >= 0) {
      const Vec3& e = d.axis_I[i];
      if (is_rotation(fr.joint)) {
        S.head<3>() = e;
        S.tail<3>() = e.cross(O - d.p_I[i]);
      } else {
        S.tail<3>() = e;
      }
    }
    d.aba_S[i] = S;
    const double qdi = fr.coord >= 0 ? qd[fr.coord] : 0.0;
    d.aba_V[i] = Vp + S * qdi;
    d.aba_c[i] = crm(Vp, S) * qdi;
    Mat6& I = d.aba_IA[i];
    I.setZero();
    if (fr.mass > 0.0) {
      const Vec3 r = d.c_I[i] - O;
      const Vec3 h = fr.mass * r;
      I.topLeftCorner<3, 3>() =
          d.Ic_I[i] + fr.mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
      I.topRightCorner<3, 3>() = skew(h);
      I.bottomLeftCorner<3, 3>() = -skew(h);
      I.bottomRightCorner<3, 3>() = fr.mass * Mat3::Identity();
    }
    Vec6 fext;
    fext.head<3>() = d.next_I[i] + (d.p_I[i] - O).cross(d.fext_I[i]);
    fext.tail<3>() = d.fext_I[i];
    d.aba_pA[i] = crf(d.aba_V[i], I * d.aba_V[i]) - fext;
  }
  // Pass 2: articulated inertias and bias forces, leaves to root.
  for (int i = n - 1; i >= 0; --i) {
    const Frame& fr = m.frames[i];
    Mat6 Ia = d.aba_IA[i];
    Vec6 pa = d.aba_pA[i];
    if (fr.coord >= 0) {
      const int c = fr.coord;
      d.aba_U[i] = d.aba_IA[i] * d.aba_S[i];
      d.aba_D[i] = d.aba_S[i].dot(d.aba_U[i]);
      if (!(d.aba_D[i] > 0.0))
        throw RunError(-1, "multibody.aba",
                       "coordinate '" + m.coords[c].name + "' has no articulated inertia");
      d.aba_u[i] = loads.tau[c] + joint_spring_force(m, c, q, qd[c]) - d.aba_S[i].dot(pa);
      Ia -= d.aba_U[i] * d.aba_U[i].transpose() / d.aba_D[i];
      pa += Ia * d.aba_c[i] + d.aba_U[i] * (d.aba_u[i] / d.aba_D[i]);
    } else {
      pa += Ia * d.aba_c[i];
    }
    if (fr.parent >= 0) {
      d.aba_IA[fr.parent] += Ia;
      d.aba_pA[fr.parent] += pa;
    }
  }
  // Pass 3: accelerations, root to leaves (the inertial frame does not accelerate; gravity
  // is an applied force).
  for (int i = 0; i < n; ++i) {
    const Frame& fr = m.frames[i];
    Vec6 a = (fr.parent >= 0 ? d.aba_a[fr.parent] : Vec6::Zero()) + d.aba_c[i];
    if (fr.coord >= 0) {
      const double qddi = (d.aba_u[i] - d.aba_U[i].dot(a)) / d.aba_D[i];
      d.qdd[fr.coord] = qddi;
      a += d.aba_S[i] * qddi;
    }
    d.aba_a[i] = a;
  }
}

void hybrid_dynamics(const Model& m, const State& s, const VecX& qdd_driven, const Loads& loads,
                     Data& d) {
  const int nq = m.nq;
  FLAPSIM_CHECK(
      s.q.size() == nq && s.qd.size() == nq && qdd_driven.size() == nq && loads.tau.size() == nq,
      "hybrid_dynamics: wrong sizes");
  const VecX& q = s.q;
  const VecX& qd = s.qd;
  forward_kinematics(m, q, d);
  accumulate_frame_loads(m, loads, d);
  // RNEA with the free accelerations at zero: bias b = M_:,d q̈_d + h − Q.
  d.qdd_tmp.setZero();
  for (int c : m.driven)
    if (m.coords[c].role == Role::Prescribed) d.qdd_tmp[c] = qdd_driven[c];
  newton_euler(m, qd, d.qdd_tmp, true, d);
  for (int c = 0; c < nq; ++c) {
    const Coordinate& co = m.coords[c];
    const double proj = joint_projection(m, d, c);
    if (co.role == Role::MasslessFirstOrder) {
      // C q̇ = Q_other − K (q − q_rest): Q_other = −proj + loads.tau (no inertia in the subtree).
      d.rate[c] = (-proj + loads.tau[c] - co.K * (q[c] - rest_value(m, c, q))) / co.C;
      d.tau[c] = 0.0;
      d.qdd[c] = 0.0;
    } else {
      d.tau[c] = proj - loads.tau[c] - joint_spring_force(m, c, q, qd[c]);  // bias b_c
      d.rate[c] = co.role == Role::Locked ? 0.0 : qd[c];
      d.qdd[c] = d.qdd_tmp[c];
    }
  }
  crba_impl(m, d, true);
  const int nf = static_cast<int>(m.free.size());
  if (nf > 0) {
    // Symmetric diagonal scaling S M_ff S, S = diag(M_ii^-1/2): removes the spread of scales
    // between base translations (kg) and small limb rotations (kg·m² ~ 1e-7) from the pivots.
    for (int a = 0; a < nf; ++a) {
      const double Mii = d.M(m.free[a], m.free[a]);
      if (!(Mii > 0.0))
        throw RunError(-1, "multibody.hybrid_dynamics",
                       "free coordinate '" + m.coords[m.free[a]].name + "' has no inertia");
      d.scale_f[a] = 1.0 / std::sqrt(Mii);
    }
    for (int a = 0; a < nf; ++a) {
      d.rhs_f[a] = -d.tau[m.free[a]] * d.scale_f[a];
      for (int b = 0; b < nf; ++b)
        d.Mff(a, b) = d.M(m.free[a], m.free[b]) * d.scale_f[a] * d.scale_f[b];
    }
    d.ldlt.compute(d.Mff);
    // A pivot below 1e-12 of the largest means M_ff is singular to working precision (a
    // free coordinate without inertia, or free joints in a singular configuration).
    const double dmax = d.ldlt.vectorD().cwiseAbs().maxCoeff();
    if (d.ldlt.info() != Eigen::Success || !(d.ldlt.vectorD().minCoeff() > 1e-12 * dmax))
      throw RunError(-1, "multibody.hybrid_dynamics",
                     "the free coordinates' mass matrix is singular or not positive definite");
    d.ldlt.solveInPlace(d.rhs_f);
    for (int a = 0; a < nf; ++a) d.rhs_f[a] *= d.scale_f[a];
    for (int a = 0; a < nf; ++a) {
      d.qdd[m.free[a]] = d.rhs_f[a];
      d.tau[m.free[a]] = 0.0;
    }
    for (int c : m.driven)
      for (int a = 0; a < nf; ++a) d.tau[c] += d.M(c, m.free[a]) * d.rhs_f[a];
  }
  for (int c : m.driven) d.rate[c] = m.coords[c].role == Role::Locked ? 0.0 : qd[c];
}

}  // namespace flapsim::multibody
