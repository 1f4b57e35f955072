// The control-volume force (appendix D, eq. 17) on flows with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flapsim/validation/vortex_flows.hpp"
#include "flapsim/vpm/solver.hpp"
#include "flapsim/wake/control_volume.hpp"

using flapsim::Vec3;
namespace fv = flapsim::vpm;
namespace fw = flapsim::wake;

namespace {
fv::VectorField plus_constant(const fv::VectorField& u, const Vec3& u_inf) {
  fv::VectorField v = u;
  for (int c = 0; c < 3; ++c)
    for (double& x : v.c[c]) x += u_inf[c];
  return v;
}
}  // namespace

TEST(ControlVolume, RingImpulseIsTheClosedForm) {
  // 1/2 int x x omega of a Gaussian-core ring (exp(-s^2/a^2), circulation Gamma, radius R) is
  // pi Gamma (R^2 + a^2/2) along its axis (second moment of the core: <xi^2> = a^2/2). The
  // grid field is smooth and decays like exp(-s^2/a^2): the trapezoidal rule is spectrally
  // accurate (error ~ exp(-(pi a/h)^2)), so what remains is the field's tail beyond the box
  // (exp(-(0.5 R/a)^2) ~ 2e-3 at 2.5 a from the core: the box reaches 3.5 a, 5e-6) -> 1e-5.
  fv::Grid g;
  g.h = 0.04;
  g.n = {60, 60, 40};
  g.origin = Vec3(-1.18, -1.18, -0.78);
  flapsim::validation::RingSpec ring;
  ring.center = Vec3(0.0, 0.0, 0.0);
  ring.axis = Vec3::UnitZ();
  ring.R = 0.7;
  ring.a = 0.12;
  ring.gamma = 1.3;
  const fv::VectorField w = flapsim::validation::gaussian_ring(g, ring);
  fw::Box box{Vec3(-1.12, -1.12, -0.72), Vec3(1.12, 1.12, 0.72)};
  const fw::ImpulseTerms t = fw::impulse_terms(g, box, Vec3::Zero(), w, fv::make_vector_field(g));
  const double ref = M_PI * ring.gamma * (ring.R * ring.R + 0.5 * ring.a * ring.a);
  EXPECT_NEAR(t.impulse[2] / ref, 1.0, 1e-5);
  EXPECT_LT(std::hypot(t.impulse[0], t.impulse[1]), 1e-10 * ref);
  // x_ref matters only through the surface terms: with omega = 0 on S and int omega = 0 the
  // volume impulse does not depend on it.
  const fw::ImpulseTerms t2 =
      fw::impulse_terms(g, box, Vec3(0.3, -0.2, 0.1), w, fv::make_vector_field(g));
  EXPECT_LT((t2.impulse - t.impulse).norm(), 1e-6 * ref);
}

TEST(ControlVolume, FreeRingCrossingTheSurfaceFeelsNoForce) {
  // No body: eq. 17 must give no force while a free ring, carried by a free stream, leaves the
  // box through a face. Meanwhile the volume impulse and the surface terms each change by
  // rho dI/dt ~ rho pi Gamma R^2 / (crossing time), and must cancel. Error budget of the
  // residual, relative to the peak rho |dI/dt|: the trapezoidal quadrature of the core cut by
  // the face, O((h/a)^2/12) ~ 1 % at a/h = 3; the central difference in time,
  // O((dt/tau)^2/6) ~ 0.5 % with tau ~ 2a/U the crossing time of the core; the VPM's own
  // impulse error over the run (< 1 %, vortex-ring case) -> 5 %.
  fv::VpmOptions o;
  o.grid.h = 0.05;
  o.grid.n = {72, 40, 40};
  o.grid.origin = Vec3(-1.8, -0.975, -0.975);
  o.u_inf = Vec3(1.0, 0, 0);
  fv::VpmSolver s(o);
  flapsim::validation::RingSpec ring;
  ring.center = Vec3(-0.7, 0, 0);
  ring.axis = Vec3::UnitX();
  ring.R = 0.4;
  ring.a = 0.15;
  ring.gamma = 1.0;
  s.add_vorticity_field(flapsim::validation::gaussian_ring(s.grid(), ring));
  const double rho = 1.2;
  fw::ControlVolumeForce cv(s.grid(), fw::Box{Vec3(-1.5, -0.75, -0.75), Vec3(0.0, 0.75, 0.75)},
                            Vec3(-0.7, 0, 0), rho);
  const double dt = 0.02;
  double worst = 0, max_didt = 0;
  for (int step = 0; step < 50; ++step) {
    cv.push(s.time(), s.vorticity(), plus_constant(s.wake_velocity(), o.u_inf));
    if (cv.ready()) {
      const auto r = cv.result();
      worst = std::max(worst, r.force.norm());
      max_didt = std::max(max_didt, rho * r.d_impulse_dt.norm());
    }
    s.step(dt);
  }
  RecordProperty("max_rho_dIdt", std::to_string(max_didt));
  RecordProperty("max_force", std::to_string(worst));
  std::printf("peak rho|dI/dt| %.4f N, largest |F| %.4f N (%.2f %%)\n", max_didt, worst,
              100 * worst / max_didt);
  // The ring did cross the face: most of its impulse rho pi Gamma R^2 left within ~0.3 s.
  EXPECT_GT(max_didt, rho * M_PI * ring.gamma * ring.R * ring.R);
  EXPECT_LT(worst, 0.05 * max_didt);
}
