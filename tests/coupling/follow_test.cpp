// The domain follows the bird (CouplingOptions::follow_body, vpm::VpmSolver::shift_grid): the
// grid moved under a fixed bird leaves its forces unchanged, and the shift rule keeps a dead
// band of one cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "flapsim/coupling/control_volume.hpp"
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

TEST(FollowBody, ControlVolumeBoxesMoveWithTheGridAndRestartTheirRecord) {
  // Birds b and c fly the same flow; under b the grid moves one cell forward after its 4th
  // step, and b's box moves with it (by h); c's box sits from the start where b's box goes. b's
  // box has no force for the two samples after the move (eq. 17's central difference needs three
  // samples of one box) and then measures what c's measures.
  CouplingOptions o = tiny();
  o.vpm.outflow.enabled = false;  // then the grid's move leaves the flow unchanged (test above)
  CoupledBird b(o), c(o);
  const double h = o.vpm.grid.h;
  const wake::Box box{Vec3(-0.65, -0.75, -0.55), Vec3(0.25, 0.75, 0.55)};
  const wake::Box ahead{box.lo + Vec3(h, 0, 0), box.hi + Vec3(h, 0, 0)};
  BirdControlVolume cb(b, {box}, Vec3::Zero(), "test"), cc(c, {ahead}, Vec3::Zero(), "test");
  const Vec3 lo0 = cb.box(0).snapped_box().lo;
  std::vector<bool> ready_b;
  double worst = 0;
  for (int i = 0; i < 9; ++i) {
    cb.before_step(b);
    cc.before_step(c);
    const double t = b.state().t;
    ASSERT_EQ(b.step().status, Status::ok);
    ASSERT_EQ(c.step().status, Status::ok);
    cb.after_step(b, t);
    cc.after_step(c, t);
    ready_b.push_back(cb.ready());
    if (cb.ready() && i > 3) {
      const Vec3 fb = cb.box(0).result().force, fc = cc.box(0).result().force;
      worst = std::max(worst, (fb - fc).norm() / fc.norm());
    }
    if (i == 3) b.flow().shift_grid({1, 0, 0});
  }
  EXPECT_EQ(cb.moves(), 1);
  EXPECT_EQ(cc.moves(), 0);
  EXPECT_NEAR(cb.box(0).snapped_box().lo.x(), lo0.x() + h, 1e-12);
  // Samples 0-1: filling; 2-3: ready; the move before sample 4: 4-5 filling again; 6-8 ready.
  const std::vector<bool> expected{false, false, true, true, false, false, true, true, true};
  EXPECT_EQ(ready_b, expected);
  // Same box, same flow up to the grid move's edge effect (7e-7 of the lines' force, test
  // above; measured here: 6.6e-6 of the control-volume force): 1e-4 leaves room for it; a box on
  // the wrong nodes or a stale sub-grid origin changes the force by tens of per cent.
  EXPECT_LT(worst, 1e-4) << worst;
}

}  // namespace
}  // namespace flapsim::coupling
