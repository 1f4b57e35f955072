// multibody: Model and ModelBuilder (see model.hpp).
#include "flapsim/multibody/model.hpp"

#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>

#include "flapsim/core/error.hpp"

namespace flapsim::multibody {

bool is_rotation(JointType t) {
  return t == JointType::Rx || t == JointType::Ry || t == JointType::Rz;
}

Vec3 joint_axis(JointType t) {
  switch (t) {
    case JointType::Rx:
    case JointType::Tx:
      return Vec3::UnitX();
    case JointType::Ry:
    case JointType::Ty:
      return Vec3::UnitY();
    case JointType::Rz:
    case JointType::Tz:
      return Vec3::UnitZ();
    case JointType::Fixed:
      break;
  }
  return Vec3::Zero();
}

const char* to_string(JointType t) {
  switch (t) {
    case JointType::Rx:
      return "Rx";
    case JointType::Ry:
      return "Ry";
    case JointType::Rz:
      return "Rz";
    case JointType::Tx:
      return "Tx";
    case JointType::Ty:
      return "Ty";
    case JointType::Tz:
      return "Tz";
    case JointType::Fixed:
      return "Fixed";
  }
  return "?";
}

const char* to_string(Role r) {
  switch (r) {
    case Role::Free:
      return "free";
    case Role::Prescribed:
      return "prescribed";
    case Role::Locked:
      return "locked";
    case Role::MasslessFirstOrder:
      return "massless-first-order";
  }
  return "?";
}

int Model::frame_index(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(frames.size()); ++i)
    if (frames[i].name == name) return i;
  throw InputError("multibody model", "unknown frame '" + name + "'");
}

int Model::coord_index(const std::string& name) const {
  for (int i = 0; i < nq; ++i)
    if (coords[i].name == name) return i;
  throw InputError("multibody model", "unknown coordinate '" + name + "'");
}

double Model::total_mass() const {
  double s = 0.0;
  for (const auto& f : frames) s += f.mass;
  return s;
}

VecX Model::neutral_q() const {
  VecX q = VecX::Zero(nq);
  for (int i = 0; i < nq; ++i)
    if (coords[i].role == Role::Locked) q[i] = coords[i].lock_value;
  return q;
}

// ---- builder -------------------------------------------------------------------------------

int ModelBuilder::add_frame(const std::string& name, int parent, JointType joint,
                            const Vec3& p_parent, const Mat3& R_parent) {
  const int n = static_cast<int>(m_.frames.size());
  if (parent < -1 || parent >= n)
    throw InputError("multibody model", "frame '" + name + "': parent index " +
                                            std::to_string(parent) + " is not an earlier frame");
  for (const auto& f : m_.frames)
    if (f.name == name) throw InputError("multibody model", "duplicate frame name '" + name + "'");
  if (!((R_parent.transpose() * R_parent - Mat3::Identity()).norm() < 1e-9 &&
        R_parent.determinant() > 0.0))
    throw InputError("multibody model", "frame '" + name + "': R_parent is not a rotation");
  Frame f;
  f.name = name;
  f.parent = parent;
  f.joint = joint;
  f.R_parent_joint = R_parent;
  f.p_parent_joint = p_parent;
  if (joint != JointType::Fixed) {
    f.coord = m_.nq++;
    Coordinate c;
    c.name = name;
    c.frame = n;
    c.type = joint;
    m_.coords.push_back(c);
  }
  m_.frames.push_back(f);
  return n;
}

void ModelBuilder::set_body(int frame, double mass, const Vec3& com, const Mat3& inertia_com) {
  FLAPSIM_CHECK(frame >= 0 && frame < frame_count(), "set_body: frame index out of range");
  const std::string& nm = m_.frames[frame].name;
  if (!(mass >= 0.0) || !std::isfinite(mass))
    throw InputError("multibody model", "body '" + nm + "': mass must be >= 0");
  if ((inertia_com - inertia_com.transpose()).norm() > 1e-12 * (1.0 + inertia_com.norm()))
    throw InputError("multibody model", "body '" + nm + "': inertia is not symmetric");
  Eigen::SelfAdjointEigenSolver<Mat3> es(inertia_com);
  if (es.eigenvalues().minCoeff() < -1e-12 * (1.0 + inertia_com.norm()))
    throw InputError("multibody model", "body '" + nm + "': inertia is not positive semi-definite");
  Frame& f = m_.frames[frame];
  f.mass = mass;
  f.com = com;
  f.inertia_com = 0.5 * (inertia_com + inertia_com.transpose());
}

void ModelBuilder::set_role(int coord, Role role, double lock_value) {
  FLAPSIM_CHECK(coord >= 0 && coord < m_.nq, "set_role: coordinate index out of range");
  m_.coords[coord].role = role;
  m_.coords[coord].lock_value = lock_value;
}

void ModelBuilder::set_joint_spring(int coord, double K, double C, double q_rest) {
  FLAPSIM_CHECK(coord >= 0 && coord < m_.nq, "set_joint_spring: coordinate index out of range");
  if (!(K >= 0.0) || !(C >= 0.0))
    throw InputError("multibody model",
                     "coordinate '" + m_.coords[coord].name + "': K and C must be >= 0");
  m_.coords[coord].K = K;
  m_.coords[coord].C = C;
  m_.coords[coord].q_rest = q_rest;
}

void ModelBuilder::set_rest_coupling(int coord, int ref_coord, double gain) {
  FLAPSIM_CHECK(coord >= 0 && coord < m_.nq, "set_rest_coupling: coordinate out of range");
  FLAPSIM_CHECK(ref_coord >= -1 && ref_coord < m_.nq && ref_coord != coord,
                "set_rest_coupling: reference coordinate out of range");
  m_.coords[coord].rest_ref = ref_coord;
  m_.coords[coord].rest_gain = gain;
}

int ModelBuilder::add_point_spring(const std::string& name, int frame_a, const Vec3& p_a,
                                   int frame_b, const Vec3& p_b, double K, double L0) {
  if (frame_a < 0 || frame_a >= frame_count() || frame_b < 0 || frame_b >= frame_count())
    throw InputError("multibody model", "point spring '" + name + "': frame index out of range");
  if (!(K >= 0.0) || !(L0 >= 0.0))
    throw InputError("multibody model", "point spring '" + name + "': K and L0 must be >= 0");
  m_.springs.push_back({name, frame_a, p_a, frame_b, p_b, K, L0});
  return static_cast<int>(m_.springs.size()) - 1;
}

void ModelBuilder::set_gravity(const Vec3& g_I) { m_.gravity_I = g_I; }

int ModelBuilder::coord_of(int frame) const {
  FLAPSIM_CHECK(frame >= 0 && frame < frame_count(), "coord_of: frame index out of range");
  return m_.frames[frame].coord;
}

Model ModelBuilder::build() const {
  Model m = m_;
  const int n = static_cast<int>(m.frames.size());
  m.subtree_mass.assign(n, 0.0);
  for (int i = n - 1; i >= 0; --i) {
    m.subtree_mass[i] += m.frames[i].mass;
    if (m.frames[i].parent >= 0) m.subtree_mass[m.frames[i].parent] += m.subtree_mass[i];
  }
  m.reference_frame = -1;
  for (int i = 0; i < n; ++i)
    if (m.frames[i].mass > 0.0) {
      m.reference_frame = i;
      break;
    }
  // Which frames lie below (or at) a massless first-order joint.
  std::vector<int> massless_root(n, -1);
  for (int i = 0; i < n; ++i) {
    const int p = m.frames[i].parent;
    if (p >= 0) massless_root[i] = massless_root[p];
    const int c = m.frames[i].coord;
    if (c >= 0 && m.coords[c].role == Role::MasslessFirstOrder && massless_root[i] < 0)
      massless_root[i] = c;
  }
  m.free.clear();
  m.driven.clear();
  m.massless.clear();
  for (int c = 0; c < m.nq; ++c) {
    const Coordinate& co = m.coords[c];
    const int f = co.frame;
    const std::string where = "multibody model";
    if (co.rest_ref >= m.nq) throw InputError(where, "coordinate '" + co.name + "': bad rest_ref");
    switch (co.role) {
      case Role::Free:
        if (massless_root[f] >= 0)
          throw InputError(where, "coordinate '" + co.name +
                                      "' is free but lies in the massless subtree of '" +
                                      m.coords[massless_root[f]].name + "'");
        if (!(m.subtree_mass[f] > 0.0))
          throw InputError(where, "coordinate '" + co.name +
                                      "' is free but moves no mass (make it locked, prescribed "
                                      "or massless first-order)");
        m.free.push_back(c);
        break;
      case Role::Prescribed:
      case Role::Locked:
        m.driven.push_back(c);
        break;
      case Role::MasslessFirstOrder:
        if (!(co.C > 0.0))
          throw InputError(
              where, "massless first-order coordinate '" + co.name + "' needs a damping C > 0");
        if (m.subtree_mass[f] != 0.0)
          throw InputError(where, "massless first-order coordinate '" + co.name +
                                      "' carries mass in its subtree");
        m.massless.push_back(c);
        break;
    }
  }
  return m;
}

}  // namespace flapsim::multibody
