// bird: MJCF writer (see mjcf.hpp).
#include "flapsim/bird/mjcf.hpp"

#include <charconv>
#include <sstream>
#include <vector>

#include "flapsim/core/error.hpp"

namespace flapsim::bird {

namespace mb = flapsim::multibody;

namespace {

// Shortest text that reads back to the same double.
std::string num(double x) {
  if (x == 0.0) return "0";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}
std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }
std::string mj_name(std::string s) {
  for (char& c : s)
    if (c == '.') c = '_';
  return s;
}
const char* axis_text(mb::JointType t) {
  switch (t) {
    case mb::JointType::Rx:
    case mb::JointType::Tx:
      return "1 0 0";
    case mb::JointType::Ry:
    case mb::JointType::Ty:
      return "0 1 0";
    case mb::JointType::Rz:
    case mb::JointType::Tz:
      return "0 0 1";
    default:
      return "0 0 0";
  }
}

struct Writer {
  const Bird& b;
  const MjcfOptions& opt;
  const mb::Model& m;
  std::ostringstream o;
  std::vector<std::vector<int>> massive_children;  // per massive frame (+1 for world)

  // Names of the MuJoCo bodies: the bird's own names for the massive frames.
  std::string body_name(int f) const {
    if (f == b.body) return "body";
    for (int s = 0; s < 2; ++s) {
      const std::string side = s == 0 ? "right_" : "left_";
      if (f == b.wing[s].arm) return side + "arm";
      if (f == b.wing[s].forearm) return side + "forearm";
      if (f == b.wing[s].hand) return side + "hand";
    }
    return mj_name(m.frames[f].name);
  }
  int massive_parent(int f) const {
    int p = m.frames[f].parent;
    while (p >= 0 && m.frames[p].mass <= 0.0) p = m.frames[p].parent;
    return p;
  }
  // Chain of frames from just below the massive parent down to f.
  std::vector<int> chain(int f) const {
    std::vector<int> c;
    const int mp = massive_parent(f);
    for (int g = f; g != mp; g = m.frames[g].parent) c.insert(c.begin(), g);
    return c;
  }

  void body(int f, int depth) {
    const std::string ind(2 * depth, ' ');
    const std::vector<int> c = chain(f);
    for (std::size_t i = 1; i < c.size(); ++i) {
      const mb::Frame& fr = m.frames[c[i]];
      FLAPSIM_CHECK(
          fr.p_parent_joint.norm() == 0.0 && fr.R_parent_joint.isIdentity(0.0),
          "MJCF export: frame '" + fr.name + "' has an offset inside a merged joint chain");
    }
    const mb::Frame& first = m.frames[c.front()];
    const Quat qf(first.R_parent_joint);
    o << ind << "<body name=\"" << body_name(f) << "\" pos=\"" << vec(first.p_parent_joint)
      << "\" quat=\"" << num(qf.w()) << " " << num(qf.x()) << " " << num(qf.y()) << " "
      << num(qf.z()) << "\">\n";
    const mb::Frame& fm = m.frames[f];
    const Mat3& I = fm.inertia_com;
    o << ind << "  <inertial pos=\"" << vec(fm.com) << "\" mass=\"" << num(fm.mass)
      << "\" fullinertia=\"" << num(I(0, 0)) << " " << num(I(1, 1)) << " " << num(I(2, 2)) << " "
      << num(I(0, 1)) << " " << num(I(0, 2)) << " " << num(I(1, 2)) << "\"/>\n";
    const bool free = opt.free_joint && f == b.body;
    if (free) {
      o << ind << "  <freejoint name=\"body_free\"/>\n";
    } else {
      for (int g : c) {
        const mb::Frame& fr = m.frames[g];
        if (fr.joint == mb::JointType::Fixed) continue;
        const mb::Coordinate& co = m.coords[fr.coord];
        std::string jn = mj_name(co.name);
        for (int k = 0; k < 6; ++k)
          if (b.body_coord[k] == fr.coord) jn = std::string("body_") + body_coord_name(k);
        o << ind << "  <joint name=\"" << jn << "\" type=\""
          << (mb::is_rotation(fr.joint) ? "hinge" : "slide") << "\" axis=\"" << axis_text(fr.joint)
          << "\" limited=\"false\" damping=\"" << num(co.C) << "\" stiffness=\"" << num(co.K)
          << "\" springref=\"" << num(co.q_rest) << "\" armature=\"0\"/>\n";
      }
    }
    // Visual geoms (no mass, no contacts).
    if (f == b.body) {
      o << ind << "  <geom type=\"ellipsoid\" size=\"" << vec(body_semi_axes(b.anatomy))
        << "\" density=\"0\" contype=\"0\" conaffinity=\"0\" rgba=\"0.7 0.6 0.5 1\"/>\n";
    } else {
      const Vec3 tip = 2.0 * fm.com;  // bones: CoM at mid-length
      o << ind << "  <geom type=\"cylinder\" fromto=\"0 0 0 " << vec(tip) << "\" size=\""
        << num(b.anatomy.bone_radius)
        << "\" density=\"0\" contype=\"0\" conaffinity=\"0\" rgba=\"0.3 0.4 0.8 1\"/>\n";
    }
    for (int ch : massive_children[f + 1]) body(ch, depth + 1);
    o << ind << "</body>\n";
  }

  std::string run() {
    const int n = static_cast<int>(m.frames.size());
    massive_children.assign(n + 1, {});
    for (int f = 0; f < n; ++f)
      if (m.frames[f].mass > 0.0) massive_children[massive_parent(f) + 1].push_back(f);
    o << "<!-- flapsim: rigid skeleton of the bird (feathers omitted). Units SI; flapsim axes: X\n"
         "     forward, Y right wing, Z down (gravity +Z). Joint order and signs = flapsim's\n"
         "     coordinates, so qpos = q. -->\n";
    o << "<mujoco model=\"" << opt.model_name << "\">\n";
    o << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
    o << "  <option timestep=\"" << num(opt.timestep) << "\" gravity=\"" << vec(m.gravity_I)
      << "\" integrator=\"RK4\"/>\n";
    o << "  <worldbody>\n";
    for (int f : massive_children[0]) body(f, 2);
    o << "  </worldbody>\n</mujoco>\n";
    return o.str();
  }
};

}  // namespace

std::string to_mjcf(const Bird& b, const MjcfOptions& opt) {
  Writer w{b, opt, b.model, {}, {}};
  return w.run();
}

}  // namespace flapsim::bird
