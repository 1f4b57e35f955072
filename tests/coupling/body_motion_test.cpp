// The body of a running coupled bird switched between held, straight-flying and free
// (CoupledBird::set_body_motion): a prescribed coordinate follows its line exactly, a freed one
// starts from the rate it had, and the freed bird obeys Newton's second law for its centre of
// gravity under the applied loads and gravity.
#include <gtest/gtest.h>

#include <cmath>

#include "flapsim/coupling/step.hpp"
#include "settled_bird.hpp"

namespace flapsim::coupling {
namespace {

using multibody::Role;

TEST(BodyMotion, PrescribedCoordinateFliesStraightAndAFreedOneKeepsItsRate) {
  CoupledBird b(test::tiny_options());
  const int cx = b.bird().body_coord[bird::kBodyX];
  b.step();
  const double x0 = b.state().q[cx], t0 = b.state().t;
  BodyMotion m;
  m.role[bird::kBodyX] = Role::Prescribed;
  m.rate[bird::kBodyX] = -1.0;
  b.set_body_motion(m);
  for (int i = 0; i < 5; ++i) b.step();
  // x = x0 + v (t - t0) is imposed, not integrated: exact to round-off.
  EXPECT_NEAR(b.state().q[cx], x0 - (b.state().t - t0), 1e-12);
  EXPECT_DOUBLE_EQ(b.state().qd[cx], -1.0);
  m.role[bird::kBodyX] = Role::Free;
  b.set_body_motion(m);
  EXPECT_DOUBLE_EQ(b.state().qd[cx], -1.0);  // no jump of the speed at the release
  m.role[bird::kBodyX] = Role::Locked;
  b.set_body_motion(m);
  EXPECT_DOUBLE_EQ(b.state().qd[cx], 0.0);
  const double x1 = b.state().q[cx];
  b.step();
  EXPECT_DOUBLE_EQ(b.state().q[cx], x1);  // held where it stopped
}

TEST(BodyMotion, FreedBirdObeysNewtonsSecondLawForItsCentreOfGravity) {
  CoupledBird b(test::tiny_options(25));  // 4 cells more ahead: the tips stay inside the grid
  b.step();
  b.step();
  BodyMotion m;
  for (int c : {bird::kBodyX, bird::kBodyZ, bird::kBodyPitch}) m.role[c] = Role::Free;
  b.set_body_motion(m);
  b.set_body_damping({3.0, 0, 3.0, 0, 0.02, 0});  // the soft release's dampers are loads too
  const double M = b.bird().model.total_mass();
  const Vec3 g = b.bird().model.gravity_I;
  double worst = 0, scale = 0;
  StepReport prev = b.step();
  Vec3 F_prev, Mo;
  total_load(b.loads(), b.data_at_lines(), Vec3::Zero(), F_prev, Mo);
  for (int i = 0; i < 5; ++i) {
    const StepReport r = b.step();
    ASSERT_EQ(r.status, Status::ok) << r.status_detail;
    // Over [t_n, t_n+1] the loads of step n are held: M (v_cg(t_n+1) - v_cg(t_n)) = (F + M g) dt
    // exactly for the exact motion; the multibody's RK4 substeps (dt/10) integrate the internal
    // motion with O(dt^4) error, far below 1e-6 of the impulse (measured: 1e-16 N s).
    const Vec3 lhs = M * (r.v_cg - prev.v_cg), rhs = (F_prev + M * g) * b.options().dt;
    worst = std::max(worst, (lhs - rhs).norm());
    scale = std::max(scale, rhs.norm());
    prev = r;
    total_load(b.loads(), b.data_at_lines(), Vec3::Zero(), F_prev, Mo);
  }
  EXPECT_LT(worst, 1e-6 * scale);
  EXPECT_GT(scale, 0.01);  // the bird did accelerate: the check is not 0 = 0
}

TEST(BodyMotion, DamperLoadOpposesTheRate) {
  CoupledBird b(test::tiny_options());
  BodyMotion m;
  m.role[bird::kBodyX] = Role::Prescribed;
  m.rate[bird::kBodyX] = 2.0;
  b.set_body_motion(m);
  b.step();
  Vec3 F0, M0;
  total_load(b.loads(), b.data_at_lines(), Vec3::Zero(), F0, M0);
  b.set_body_damping({5.0, 0, 0, 0, 0, 0});
  CoupledBird c(test::tiny_options());
  c.set_body_motion(m);
  c.set_body_damping({5.0, 0, 0, 0, 0, 0});
  c.step();
  Vec3 F1, M1;
  total_load(c.loads(), c.data_at_lines(), Vec3::Zero(), F1, M1);
  // Same flow and motion: the loads differ by the damper alone, -C v along X (N).
  EXPECT_NEAR(F1.x() - F0.x(), -5.0 * 2.0, 1e-9);
  EXPECT_NEAR(F1.z() - F0.z(), 0.0, 1e-9);
  // Relative to a reference rate: -C (v - rate).
  CoupledBird e(test::tiny_options());
  e.set_body_motion(m);
  e.set_body_damping({5.0, 0, 0, 0, 0, 0}, {1.5, 0, 0, 0, 0, 0});
  e.step();
  Vec3 F2, M2;
  total_load(e.loads(), e.data_at_lines(), Vec3::Zero(), F2, M2);
  EXPECT_NEAR(F2.x() - F0.x(), -5.0 * (2.0 - 1.5), 1e-9);
}

}  // namespace
}  // namespace flapsim::coupling
