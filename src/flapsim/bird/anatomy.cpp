// bird: anatomy spec defaults (appendix A, section 4.1) and rigid-body properties.
#include "flapsim/bird/anatomy.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flapsim/core/error.hpp"

namespace flapsim::bird {

const char* to_string(Bone b) {
  switch (b) {
    case Bone::Arm:
      return "arm";
    case Bone::Forearm:
      return "forearm";
    case Bone::Hand:
      return "hand";
  }
  return "?";
}

const char* feather_name(int i) {
  static const char* names[kFeathers] = {"p3", "p2", "p1", "s1", "s2", "s3", "s4"};
  FLAPSIM_CHECK(i >= 0 && i < kFeathers, "feather index out of range");
  return names[i];
}

AnatomySpec AnatomySpec::ibis() {
  AnatomySpec a;
  // Table 4 lengths; attachment points and rest fan: docs/bird.md "Control-feathers".
  //              length  bone           position  rest_spread (rad)
  a.feathers[kP3] = {0.25, Bone::Hand, 1.0, -kPi / 2};
  a.feathers[kP2] = {0.275, Bone::Hand, 0.5, -68.0 * kDegToRad};
  a.feathers[kP1] = {0.25, Bone::Hand, 0.0, -46.0 * kDegToRad};
  a.feathers[kS1] = {0.225, Bone::Forearm, 0.5, -26.0 * kDegToRad};
  a.feathers[kS2] = {0.2, Bone::Forearm, 0.0, -1.0 * kDegToRad};
  a.feathers[kS3] = {0.175, Bone::Arm, 0.5, 6.0 * kDegToRad};
  a.feathers[kS4] = {0.15, Bone::Arm, 0.0, 4.0 * kDegToRad};
  return a;
}

AnatomySpec AnatomySpec::pigeon() {
  AnatomySpec a = ibis();
  a.l_arm = 0.0454;
  a.l_forearm = 0.0549;
  a.l_hand = 0.0336;
  const double scale = 0.20 / a.feathers[kP3].length;  // l_p3 = 20 cm (section 4.1)
  for (auto& f : a.feathers) f.length *= scale;
  return a;
}

void validate(const AnatomySpec& a) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("anatomy", what);
  };
  need(a.body_mass > 0, "body mass must be positive");
  need(a.body_frontal_area > 0, "body frontal area must be positive");
  need(a.body_length > 0, "body length must be positive");
  need(a.wing_mass > 0, "wing mass must be positive");
  need(a.l_arm > 0 && a.l_forearm > 0 && a.l_hand > 0, "bone lengths must be positive");
  need(a.bone_radius > 0, "bone radius must be positive");
  need(a.shoulder_B.y() > 0, "the right shoulder must be on the right side (y > 0)");
  need(a.K_camber >= 0 && a.C_camber > 0 && a.C_spread > 0,
       "feather springs must be >= 0 and dampers > 0 (massless first-order joints)");
  for (int i = 0; i < kFeathers; ++i) {
    const FeatherSpec& f = a.feathers[i];
    const std::string n = feather_name(i);
    need(f.length > 0, "feather " + n + ": length must be positive");
    need(f.position >= 0 && f.position <= 1, "feather " + n + ": position must be in [0, 1]");
  }
  need(a.feathers[kP3].bone == Bone::Hand && a.feathers[kP3].position == 1.0 &&
           std::abs(a.feathers[kP3].rest_spread + kPi / 2) < 1e-12,
       "p3 must sit on the hand tip, aligned with the hand (rest_spread = -90 deg)");
  for (double k : a.K_tendon) need(k >= 0, "tendon stiffness must be >= 0");
  need(a.K_s4s4 >= 0 && a.L0_s4s4 >= 0, "s4-s4 tendon: stiffness and rest length must be >= 0");
}

Vec3 body_semi_axes(const AnatomySpec& a) {
  const double b = std::sqrt(a.body_frontal_area / kPi);  // π b c = S_b with b = c
  return {0.5 * a.body_length, b, b};
}

Mat3 body_inertia(const AnatomySpec& a) {
  const Vec3 s = body_semi_axes(a);
  const double m5 = a.body_mass / 5.0;
  return Vec3(m5 * (s.y() * s.y() + s.z() * s.z()), m5 * (s.x() * s.x() + s.z() * s.z()),
              m5 * (s.x() * s.x() + s.y() * s.y()))
      .asDiagonal();
}

double bone_length(const AnatomySpec& a, Bone b) {
  switch (b) {
    case Bone::Arm:
      return a.l_arm;
    case Bone::Forearm:
      return a.l_forearm;
    case Bone::Hand:
      return a.l_hand;
  }
  return 0.0;
}

double bone_mass(const AnatomySpec& a, Bone b) {
  return a.wing_mass * bone_length(a, b) / (a.l_arm + a.l_forearm + a.l_hand);
}

Mat3 bone_inertia(const AnatomySpec& a, Bone b) {
  const double m = bone_mass(a, b), l = bone_length(a, b), r = a.bone_radius;
  const double It = m * (3.0 * r * r + l * l) / 12.0, Ia = 0.5 * m * r * r;
  return Vec3(It, Ia, It).asDiagonal();
}

double forearm_twist(const AnatomySpec& a, double xi, double q_wY) {
  return q_wY * std::clamp(xi / a.l_forearm, 0.0, 1.0);
}

}  // namespace flapsim::bird
