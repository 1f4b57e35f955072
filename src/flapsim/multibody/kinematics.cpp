// multibody: forward kinematics and Jacobians (see kinematics.hpp). Recursions in inertial
// components: a frame's joint axis is fixed in its parent, so d(axis)/dt = ω_parent × axis.
#include "flapsim/multibody/kinematics.hpp"

#include <cmath>

#include "flapsim/core/error.hpp"

namespace flapsim::multibody {
namespace {

// R = A * Rot_k(q), elementary rotation about local axis k, computed on two columns.
inline void rotate_columns(const Mat3& A, JointType t, double q, Mat3& R) {
  const double c = std::cos(q), s = std::sin(q);
  switch (t) {
    case JointType::Rx:
      R.col(0) = A.col(0);
      R.col(1) = c * A.col(1) + s * A.col(2);
      R.col(2) = c * A.col(2) - s * A.col(1);
      break;
    case JointType::Ry:
      R.col(0) = c * A.col(0) - s * A.col(2);
      R.col(1) = A.col(1);
      R.col(2) = s * A.col(0) + c * A.col(2);
      break;
    case JointType::Rz:
      R.col(0) = c * A.col(0) + s * A.col(1);
      R.col(1) = c * A.col(1) - s * A.col(0);
      R.col(2) = A.col(2);
      break;
    default:
      R = A;
  }
}

inline int axis_index(JointType t) {
  switch (t) {
    case JointType::Rx:
    case JointType::Tx:
      return 0;
    case JointType::Ry:
    case JointType::Ty:
      return 1;
    case JointType::Rz:
    case JointType::Tz:
      return 2;
    default:
      return -1;
  }
}

void positions(const Model& m, const VecX& q, Data& d) {
  const int n = static_cast<int>(m.frames.size());
  for (int i = 0; i < n; ++i) {
    const Frame& f = m.frames[i];
    Mat3 Rj;
    if (f.parent >= 0) {
      Rj.noalias() = d.R_I[f.parent] * f.R_parent_joint;
      d.p_I[i] = d.p_I[f.parent] + d.R_I[f.parent] * f.p_parent_joint;
    } else {
      Rj = f.R_parent_joint;
      d.p_I[i] = f.p_parent_joint;
    }
    const int k = axis_index(f.joint);
    if (k < 0) {
      d.R_I[i] = Rj;
      d.axis_I[i].setZero();
    } else {
      d.axis_I[i] = Rj.col(k);
      if (is_rotation(f.joint)) {
        rotate_columns(Rj, f.joint, q[f.coord], d.R_I[i]);
      } else {
        d.R_I[i] = Rj;
        d.p_I[i] += d.axis_I[i] * q[f.coord];
      }
    }
    if (f.mass > 0.0) {
      d.c_I[i] = d.p_I[i] + d.R_I[i] * f.com;
      d.Ic_I[i].noalias() = d.R_I[i] * f.inertia_com * d.R_I[i].transpose();
    } else {
      d.c_I[i] = d.p_I[i];
      d.Ic_I[i].setZero();
    }
  }
  d.p_ref = m.reference_frame >= 0 ? d.p_I[m.reference_frame] : Vec3::Zero();
}

void velocities(const Model& m, const VecX& qd, Data& d) {
  const int n = static_cast<int>(m.frames.size());
  for (int i = 0; i < n; ++i) {
    const Frame& f = m.frames[i];
    Vec3 w = Vec3::Zero(), v = Vec3::Zero();
    if (f.parent >= 0) {
      w = d.w_I[f.parent];
      v = d.v_I[f.parent] + w.cross(d.p_I[i] - d.p_I[f.parent]);
    }
    if (f.coord >= 0) {
      if (is_rotation(f.joint))
        w += d.axis_I[i] * qd[f.coord];
      else
        v += d.axis_I[i] * qd[f.coord];
    }
    d.w_I[i] = w;
    d.v_I[i] = v;
  }
}

void accelerations_impl(const Model& m, const VecX& qd, const VecX& qdd, Data& d) {
  const int n = static_cast<int>(m.frames.size());
  for (int i = 0; i < n; ++i) {
    const Frame& f = m.frames[i];
    Vec3 dw = Vec3::Zero(), a = Vec3::Zero(), wp = Vec3::Zero();
    if (f.parent >= 0) {
      const int p = f.parent;
      wp = d.w_I[p];
      const Vec3 r = d.p_I[i] - d.p_I[p];
      dw = d.dw_I[p];
      a = d.a_I[p] + dw.cross(r) + wp.cross(wp.cross(r));
    }
    if (f.coord >= 0) {
      const Vec3& e = d.axis_I[i];
      const double qdi = qd[f.coord], qddi = qdd[f.coord];
      if (is_rotation(f.joint))
        dw += wp.cross(e) * qdi + e * qddi;
      else
        a += 2.0 * wp.cross(e) * qdi + e * qddi;
    }
    d.dw_I[i] = dw;
    d.a_I[i] = a;
  }
}

}  // namespace

void forward_kinematics(const Model& m, const VecX& q, Data& d) {
  FLAPSIM_CHECK(q.size() == m.nq, "forward_kinematics: q has the wrong size");
  positions(m, q, d);
}

void forward_kinematics(const Model& m, const VecX& q, const VecX& qd, Data& d) {
  FLAPSIM_CHECK(q.size() == m.nq && qd.size() == m.nq, "forward_kinematics: wrong sizes");
  positions(m, q, d);
  velocities(m, qd, d);
}

void forward_kinematics(const Model& m, const VecX& q, const VecX& qd, const VecX& qdd, Data& d) {
  FLAPSIM_CHECK(q.size() == m.nq && qd.size() == m.nq && qdd.size() == m.nq,
                "forward_kinematics: wrong sizes");
  positions(m, q, d);
  velocities(m, qd, d);
  accelerations_impl(m, qd, qdd, d);
}

Vec3 point_position(const Data& d, int frame, const Vec3& p_frame) {
  return d.p_I[frame] + d.R_I[frame] * p_frame;
}

Vec3 point_velocity(const Data& d, int frame, const Vec3& p_frame) {
  return d.v_I[frame] + d.w_I[frame].cross(d.R_I[frame] * p_frame);
}

Vec3 point_acceleration(const Data& d, int frame, const Vec3& p_frame) {
  const Vec3 r = d.R_I[frame] * p_frame;
  const Vec3& w = d.w_I[frame];
  return d.a_I[frame] + d.dw_I[frame].cross(r) + w.cross(w.cross(r));
}

Vec3 to_frame(const Data& d, int frame, const Vec3& x_I) {
  return d.R_I[frame].transpose() * (x_I - d.p_I[frame]);
}

bool is_ancestor(const Model& m, int anc, int frame) {
  for (int i = frame; i >= 0; i = m.frames[i].parent)
    if (i == anc) return true;
  return false;
}

void frame_jacobian(const Model& m, const Data& d, int frame, const Vec3& p_frame, MatX& J) {
  FLAPSIM_CHECK(frame >= 0 && frame < static_cast<int>(m.frames.size()),
                "frame_jacobian: frame index out of range");
  J.setZero(6, m.nq);
  const Vec3 x = point_position(d, frame, p_frame);
  for (int i = frame; i >= 0; i = m.frames[i].parent) {
    const int c = m.frames[i].coord;
    if (c < 0) continue;
    const Vec3& e = d.axis_I[i];
    if (is_rotation(m.frames[i].joint)) {
      J.block<3, 1>(0, c) = e;
      J.block<3, 1>(3, c) = e.cross(x - d.p_I[i]);
    } else {
      J.block<3, 1>(3, c) = e;
    }
  }
}

void point_jacobian(const Model& m, const Data& d, int frame, const Vec3& p_frame, MatX& J) {
  FLAPSIM_CHECK(frame >= 0 && frame < static_cast<int>(m.frames.size()),
                "point_jacobian: frame index out of range");
  J.setZero(3, m.nq);
  const Vec3 x = point_position(d, frame, p_frame);
  for (int i = frame; i >= 0; i = m.frames[i].parent) {
    const int c = m.frames[i].coord;
    if (c < 0) continue;
    const Vec3& e = d.axis_I[i];
    J.col(c) = is_rotation(m.frames[i].joint) ? Vec3(e.cross(x - d.p_I[i])) : e;
  }
}

}  // namespace flapsim::multibody
