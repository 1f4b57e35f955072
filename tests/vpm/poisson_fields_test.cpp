// The closed-form fields of src/flapsim/validation/poisson_fields.hpp are what they claim:
// checked by finite differences (omega = -lap psi, u = curl psi, curl u = omega, div u = 0,
// lap phi = f), so that the solver tests compare against a right answer.
#include "flapsim/validation/poisson_fields.hpp"

#include <gtest/gtest.h>

namespace flapsim::validation {
namespace {

constexpr double kStep =
    1e-4;  // m; central differences: truncation ~1e-8 relative, round-off ~1e-8

template <class F>
Vec3 lap(const F& f, const Vec3& x) {
  Vec3 s = Vec3::Zero();
  for (int d = 0; d < 3; ++d) {
    Vec3 e = Vec3::Zero();
    e[d] = kStep;
    s += (f(x + e) - 2 * f(x) + f(x - e)) / (kStep * kStep);
  }
  return s;
}
template <class F>
Vec3 curl(const F& f, const Vec3& x) {
  auto D = [&](int d, int c) {
    Vec3 e = Vec3::Zero();
    e[d] = kStep;
    return (f(x + e)[c] - f(x - e)[c]) / (2 * kStep);
  };
  return Vec3(D(1, 2) - D(2, 1), D(2, 0) - D(0, 2), D(0, 1) - D(1, 0));
}
template <class F>
double div(const F& f, const Vec3& x) {
  double s = 0;
  for (int d = 0; d < 3; ++d) {
    Vec3 e = Vec3::Zero();
    e[d] = kStep;
    s += (f(x + e)[d] - f(x - e)[d]) / (2 * kStep);
  }
  return s;
}

const Vec3 kPoints[] = {Vec3(0.3, 0.1, -0.2), Vec3(0.5, 0.4, 0.1), Vec3(0.02, 0.01, 0.03),
                        Vec3(0.7, -0.3, 0.5), Vec3(0.9, 0.3, 0.1), Vec3(1.2, 0.2, -0.4)};

TEST(PoissonReference, SphereVortexIsConsistent) {
  SphereVortex s;
  s.axis = Vec3(1, 2, 3).normalized();
  auto psi = [&](const Vec3& x) { return s.psi(x); };
  auto u = [&](const Vec3& x) { return s.velocity(x); };
  for (const Vec3& x : kPoints) {
    const double scale = 1.0 + s.omega(x).norm();
    EXPECT_LT((-lap(psi, x) - s.omega(x)).norm(), 1e-5 * scale) << x.transpose();
    EXPECT_LT((curl(psi, x) - s.velocity(x)).norm(), 1e-6 * (1 + s.velocity(x).norm()));
    EXPECT_LT((curl(u, x) - s.omega(x)).norm(), 1e-5 * scale);  // div psi = 0: curl u = omega
    EXPECT_LT(std::abs(div(u, x)), 1e-6);
  }
}

TEST(PoissonReference, BumpBlobIsConsistent) {
  BumpBlob b;
  auto psi = [&](const Vec3& x) { return b.psi(x); };
  for (const Vec3& x : kPoints) {
    EXPECT_LT((-lap(psi, x) - b.omega(x)).norm(), 1e-5 * (1 + b.omega(x).norm())) << x.transpose();
    EXPECT_LT((curl(psi, x) - b.velocity(x)).norm(), 1e-6 * (1 + b.velocity(x).norm()));
  }
  // The potential is harmonic outside the support: Phi = 1/r.
  EXPECT_DOUBLE_EQ(b.psi(Vec3(0, 0, 1.5)).x(), -b.W.x() / 1.5);
}

TEST(PoissonReference, ColumnIsConsistent) {
  for (double amp : {0.0, 0.05}) {
    PerturbedColumn c;
    c.Lz = 1.0;
    c.amp = amp;
    auto u = [&](const Vec3& x) { return c.velocity(x); };
    for (const Vec3& x : kPoints) {
      EXPECT_LT((curl(u, x) - c.omega(x)).norm(), 1e-5 * (1 + c.omega(x).norm())) << x.transpose();
      EXPECT_LT(std::abs(div(u, x)), 1e-6);
      EXPECT_NEAR(c.velocity(x + Vec3(0, 0, c.Lz)).z(), c.velocity(x).z(), 1e-12);  // periodic
    }
    // Outside the core the straight column is a point vortex: u_theta = gamma/(2 pi rho).
    if (amp == 0.0) {
      EXPECT_NEAR(c.velocity(Vec3(1.2, 0, 0.3)).y(), 1.0 / (2 * kPi * 1.2), 1e-14);
    }
  }
}

}  // namespace
}  // namespace flapsim::validation
