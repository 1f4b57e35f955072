// VpmSolver::shift_grid (solver_shift.cpp): the grid moved by whole cells under the particles
// changes nothing but the particles that fall outside. A vortex ring in a box that is moved
// forward and back again under it evolves as in a box that never moved.
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/validation/vortex_flows.hpp"
#include "flapsim/vpm/solver.hpp"

using namespace flapsim;
using namespace flapsim::vpm;
using namespace flapsim::validation;

namespace {

VpmOptions box() {
  VpmOptions o;
  o.grid.n = {40, 32, 32};
  o.grid.h = 4.0 / 32;
  o.grid.origin = Vec3(-2.5, -2.0, -2.0);
  o.u_inf = Vec3(-0.2, 0.0, 0.0);
  o.nu = 1e-3;
  return o;
}

RingSpec ring() {
  RingSpec r;
  r.R = 0.6;
  r.a = 0.25;
  r.axis = Vec3::UnitX();
  return r;
}

}  // namespace

TEST(VpmShiftGrid, MovingTheGridForwardAndBackLeavesTheFlowUnchanged) {
  VpmSolver a(box()), b(box());
  for (VpmSolver* s : {&a, &b}) s->add_vorticity_field(gaussian_ring(s->grid(), ring()));
  const double dt = 0.05;
  const std::vector<Vec3> probe{Vec3(0.1, 0.3, -0.2), Vec3(-0.4, 0.0, 0.55)};
  for (int n = 1; n <= 6; ++n) {
    a.step(dt);
    b.step(dt);
    if (n == 2) {
      // 3 cells forward, one sideways: the ring (radius 0.85 m with its core) stays inside.
      const Vec3 lost = b.shift_grid({3, 1, 0});
      EXPECT_EQ(lost, Vec3::Zero());
      EXPECT_NEAR(b.grid().origin.x(), -2.5 + 3 * 0.125, 1e-15);
    }
    if (n == 4) b.shift_grid({-3, -1, 0});
  }
  std::vector<Vec3> ua, ub;
  a.sample_velocity(probe, ua);
  b.sample_velocity(probe, ub);
  // The same particles on the same lattice: only the round-off of the re-snapped positions
  // (~1e-16 m relative to the 0.125 m cells) and of the other summation order separate them.
  for (std::size_t q = 0; q < probe.size(); ++q)
    EXPECT_LT((ua[q] - ub[q]).norm(), 1e-12 * ua[q].norm()) << "probe " << q;
  EXPECT_EQ(a.particles().size(), b.particles().size());
  const Vec3 Ia = a.diagnostics().linear_impulse, Ib = b.diagnostics().linear_impulse;
  EXPECT_LT((Ia - Ib).norm(), 1e-12 * Ia.norm());
}

TEST(VpmShiftGrid, ParticlesLeftOutsideAreRemovedAndCounted) {
  VpmSolver s(box());
  s.add_vorticity_field(gaussian_ring(s.grid(), ring()));
  s.step(0.05);
  const Vec3 before = s.diagnostics().total_vorticity;
  // 16 cells to the right: the left half of the old grid (Y < 0) is gone, and with it the
  // ring's left half. int omega of the ring is ~0 (its azimuthal vorticity cancels around the
  // circle); of its half it is not (-Z or +Z): the removed part is what the kept part lacks.
  const Vec3 lost = s.shift_grid({0, 16, 0});
  EXPECT_GT(std::abs(lost.z()), 1e3 * before.norm());
  EXPECT_EQ(s.total_boundary_lost(), lost);
  for (std::size_t q = 0; q < s.particles().size(); ++q)
    EXPECT_GE(s.particles().x[1][q], s.grid().origin.y() + s.grid().h);
  const Vec3 after = s.diagnostics().total_vorticity;
  // P2M conserves int omega to round-off of the sums over ~1e4 particles.
  EXPECT_LT((before - lost - after).norm(), 1e-12 * lost.norm() * 1e4);
}

TEST(VpmShiftGrid, PeriodicAxesDoNotMove) {
  VpmOptions o = box();
  o.bc[2] = Boundary::Periodic;
  VpmSolver s(o);
  EXPECT_THROW(s.shift_grid({0, 0, 1}), std::invalid_argument);
  EXPECT_NO_THROW(s.shift_grid({1, 0, 0}));
}
