// Elliptic wing in a prescribed (free-stream-convected) wake, run to steady state at a coarse
// resolution: Prandtl's lifting-line results. The validation case `elliptic-wing` does the
// same at finer resolutions, against its own tolerances (its tolerance.* keys).
#include <cmath>

#include <gtest/gtest.h>

#include "flapsim/liftingline/planform.hpp"
#include "flapsim/liftingline/prescribed_wake.hpp"
#include "flapsim/polar/thin_airfoil.hpp"

namespace flapsim::liftingline {
namespace {

struct Steady {
  double cl, cdi;
  std::vector<double> y, gamma;
};

Steady elliptic(double AR, int n, double h, double spans) {
  const double b = 1, U = 1, a = 5 * kDegToRad, c0 = 4 * b / (kPi * AR), S = b * b / AR;
  LineParams p;
  p.rho = 1.0;
  p.spacing = h;
  p.delta = 2 * h;
  p.particle_volume = h * h * h;
  std::vector<Line> lines(1);
  lines[0].polar = std::make_shared<polar::ThinAirfoilPolar>();
  PrescribedWake wake(Vec3(-U, 0, 0), 2 * h);
  const double dt = 2 * h / U;  // two sheet levels per step
  const int steps = static_cast<int>(spans * b / (U * dt));
  Steady s;
  s.y = cosine_stations(b, n);
  for (int i = 0; i < steps; ++i) {
    lines[0].geometry = straight_wing(
        s.y, [&](double y) { return elliptic_chord(y, b, c0); }, a, Vec3::Zero(), Vec3::Zero());
    EXPECT_TRUE(prescribed_wake_step(lines, wake, p, dt).converged);
  }
  const Vec3 F = lines[0].result.force;
  s.cl = -F.z() / (0.5 * p.rho * U * U * S);
  s.cdi = -F.x() / (0.5 * p.rho * U * U * S);
  for (const auto& q : lines[0].result.points) s.gamma.push_back(q.gamma);
  return s;
}

TEST(EllipticWing, CoarsePrescribedWakeIsNearPrandtl) {
  const double AR = 8, a = 5 * kDegToRad;
  const Steady s = elliptic(AR, 16, 1.0 / 32, 4);
  const double cl = 2 * kPi * a / (1 + 2 / AR), cdi = cl * cl / (kPi * AR);
  // Coarse (h = b/32, core delta = 2h, 4 spans of wake). The error is first order in delta/b
  // (measured +0.32 delta/b on C_L and -1.05 delta/b on C_Di: docs/VALIDATION.md, "Lifting line"),
  // i.e. +2 % and -6.6 % here; the bounds 3 % and 10 % leave room for the short wake (4 spans:
  // 0.3 %) but fail for a wrong lift slope or a missing factor in the downwash. The validation
  // case `elliptic-wing` applies its tolerance.* keys at the fine resolution (h = b/96).
  EXPECT_NEAR(s.cl / cl, 1.0, 0.03);
  EXPECT_NEAR(s.cdi / cdi, 1.0, 0.10);
  // Circulation: elliptic within 5 % of the root value away from the tips (|2y/b| <= 0.9).
  const double G0 = 2 * cl * (1.0 / AR) / kPi;  // 2 U S C_L / (pi b), U = b = 1
  for (std::size_t k = 0; k < s.y.size(); ++k) {
    const double e = 2 * s.y[k];
    if (std::abs(e) <= 0.9) {
      EXPECT_NEAR(s.gamma[k], G0 * std::sqrt(1 - e * e), 0.05 * G0) << k;
    }
  }
}

}  // namespace
}  // namespace flapsim::liftingline
