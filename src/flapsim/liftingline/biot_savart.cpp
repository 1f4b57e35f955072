#include "flapsim/liftingline/biot_savart.hpp"

#include <cmath>

namespace flapsim::liftingline {

Vec3 segment_velocity(const Vec3& a, const Vec3& b, const Vec3& x, double delta) {
  const Vec3 r1 = x - a, r2 = x - b, r0 = b - a;
  const double n1 = r1.norm(), n2 = r2.norm();
  const double den = n1 * n2 * (n1 * n2 + r1.dot(r2)) + 0.5 * delta * delta * r0.squaredNorm();
  if (den <= 0) return Vec3::Zero();
  return ((n1 + n2) / (4 * kPi * den)) * r1.cross(r2);
}

Vec3 particle_velocity(const Vec3& xp, const Vec3& alpha, const Vec3& x, double sigma) {
  const Vec3 r = x - xp;
  const double r2 = r.squaredNorm(), s2 = sigma * sigma;
  const double q = r2 + s2;
  const double f = (r2 + 2.5 * s2) / (q * q * std::sqrt(q));
  return (-f / (4 * kPi)) * r.cross(alpha);
}

}  // namespace flapsim::liftingline
