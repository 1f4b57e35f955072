// The domain follows the bird (CouplingOptions::follow_body, vpm::VpmSolver::shift_grid): the
// grid moved under a fixed bird leaves its forces unchanged, and the shift rule keeps a dead
// band of one cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "flapsim/coupling/step.hpp"
#include "flapsim/vpm/solver.hpp"
#include "settled_bird.hpp"

namespace flapsim::coupling {
namespace {

CouplingOptions tiny() { return test::tiny_options(23); }  // 2 cells more ahead of the bird

// Max over 8 steps of |F_a - F_b| / |F_a| between a bird whose grid stays and one whose grid
// moves two cells forward after step 3 and back after step 6.
double force_change_when_moving_the_grid(const CouplingOptions& o) {
  CoupledBird a(o), b(o);
  double worst = 0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 fa = a.step().force_line, fb = b.step().force_line;
    worst = std::max(worst, (fa - fb).norm() / fa.norm());
    if (i == 2) b.flow().shift_grid({2, 0, 0});  // the back edge stays behind the young wake
    if (i == 5) b.flow().shift_grid({-2, 0, 0});
  }
  return worst;
}

TEST(FollowBody, MovingTheGridUnderAFixedBirdLeavesItsForcesUnchanged) {
  // Without the outflow zone the two runs hold the same particles on the same lattice, but for
  // the weak remeshed vorticity on the nodes next to the grid's edges (within the kernel
  // support of an edge), which the shift removes one step before the next step's edge check
  // would (measured: 7e-7 of the force). 1e-5 bounds that; a wrong shift (particles off their
  // nodes, a stale interpolator) changes the forces by 1e-3 and more.
  CouplingOptions o = tiny();
  o.vpm.outflow.enabled = false;
  EXPECT_LT(force_change_when_moving_the_grid(o), 1e-5);
  // The outflow zone moves with the grid: its closure grad f x u, made from the small velocity
  // the wake induces at the zone, then sits elsewhere (measured: 2.4e-4 of the force on this
  // tiny grid, its zone 1 m behind the bird). Far below the resolution error (1-3 % between h
  // and h/1.5): 1e-3 bounds it.
  EXPECT_LT(force_change_when_moving_the_grid(tiny()), 1e-3);
}

TEST(FollowBody, ShiftsOnlyOnceTheDriftLeavesTheDeadBand) {
  const double h = 0.05;
  const std::array<int, 3> none{0, 0, 0};
  EXPECT_EQ(follow_cells(Vec3(0.049, -0.049, 0.0), h, none), none);
  EXPECT_EQ(follow_cells(Vec3(0.051, 0.0, -0.051), h, none), (std::array<int, 3>{1, 0, -1}));
  EXPECT_EQ(follow_cells(Vec3(-0.26, 0.0, 0.0), h, none), (std::array<int, 3>{-5, 0, 0}));
  // Once moved by one cell, a drift back across the half cell does not move it back.
  const std::array<int, 3> one{1, 0, 0};
  EXPECT_EQ(follow_cells(Vec3(0.02, 0.0, 0.0), h, one), one);
  EXPECT_EQ(follow_cells(Vec3(-0.001, 0.0, 0.0), h, one), none);
}

TEST(FollowBody, ALockedBirdNeverMovesTheGrid) {
  CouplingOptions o = tiny();
  o.follow_body = true;
  CoupledBird a(o);
  for (int i = 0; i < 4; ++i) a.step();
  EXPECT_EQ(a.grid_shift_cells(), (std::array<int, 3>{0, 0, 0}));
  EXPECT_EQ(a.flow().grid().origin, tiny().vpm.grid.origin);
}

}  // namespace
}  // namespace flapsim::coupling
