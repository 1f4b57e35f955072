// The lifting line coupled to the VPM flow solver (the glue of validation/wing_wake.cpp):
// wake-only sampling, shed particles added, bound vorticity set every step. Over the first
// span of travel of an impulsively started elliptic wing the VPM wake has hardly rolled up, so
// the line's lift history must agree with the same line in the prescribed (free-stream-
// convected) wake at the same resolution.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "flapsim/liftingline/planform.hpp"
#include "flapsim/liftingline/prescribed_wake.hpp"
#include "flapsim/polar/thin_airfoil.hpp"
#include "flapsim/vpm/solver.hpp"

namespace flapsim::liftingline {
namespace {

struct Wing {
  double b = 1, U = 10, AR = 8, h = 1.0 / 16, dt = 2 * h / U;
  LineParams p;
  std::vector<Line> lines{1};
  LineGeometry g;
  Wing() {
    p.spacing = h;
    p.delta = 2 * h;
    p.particle_volume = h * h * h;
    lines[0].polar = std::make_shared<polar::ThinAirfoilPolar>();
    const double c0 = 4 * b / (kPi * AR);
    g = straight_wing(
        cosine_stations(b, 8), [&](double y) { return elliptic_chord(y, b, c0); }, 5 * kDegToRad,
        Vec3::Zero(), Vec3::Zero());
  }
  double cl() const { return -lines[0].result.force.z() / (0.5 * p.rho * U * U * b * b / AR); }
};

TEST(VpmCoupling, EarlyLiftMatchesPrescribedWake) {
  Wing a, v;
  vpm::VpmOptions o;
  o.grid.h = v.h;
  o.grid.origin = Vec3(-1.5, -0.75, -0.5);
  o.grid.n = {32, 25, 17};
  o.u_inf = Vec3(-v.U, 0, 0);
  vpm::VpmSolver solver(o);
  a.p.convection = Vec3(-a.U, 0, 0);
  PrescribedWake wake(Vec3(-a.U, 0, 0), a.p.delta);
  double worst = 0;
  const int steps = 8;  // one span of travel
  for (int i = 0; i < steps; ++i) {
    a.lines[0].geometry = a.g;
    ASSERT_TRUE(prescribed_wake_step(a.lines, wake, a.p, a.dt).converged);
    v.lines[0].geometry = v.g;
    std::vector<Vec3> x, u;
    for (const auto& q : v.g) x.push_back(q.x);
    solver.sample_velocity(x, u, vpm::Include::WakeOnly);
    ASSERT_TRUE(solve_step(v.lines, {u}, v.p, v.dt).converged);
    std::vector<VortexParticle> shed, bound;
    shed_particles(v.lines, v.p, shed);
    bound_particles(v.lines, v.p, bound);
    std::vector<Vec3> xs, as, xb, ab;
    for (const auto& q : shed) xs.push_back(q.x), as.push_back(q.alpha);
    for (const auto& q : bound) xb.push_back(q.x), ab.push_back(q.alpha);
    solver.add_particles(xs, as);
    solver.set_bound_vorticity(xb, ab);
    end_step(v.lines);
    solver.step(v.dt);
    worst = std::max(worst, std::abs(v.cl() / a.cl() - 1));
  }
  // Same line, same shed vorticity, two wake models that differ in their regularisation (the
  // VPM's M4' interpolation + Hejlesen kernel vs the algebraic particle kernel, both ~2h, at a
  // coarse h = b/16) and in the VPM wake's transport by its own downwash: measured 3.7 %; 5 %
  // leaves room, while losing the shed wake (or its sign) changes C_L by tens of per cent.
  EXPECT_LT(worst, 0.05);
  std::printf("max |CL_vpm / CL_prescribed - 1| over the first span: %.4f\n", worst);
}

}  // namespace
}  // namespace flapsim::liftingline
