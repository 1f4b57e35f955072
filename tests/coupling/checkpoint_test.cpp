// CoupledBird::save / load (coupling/checkpoint.hpp): a bird restored from a checkpoint of
// another, built from the same options, steps on bit-identically, with a gait transition under
// way and its body freed; a checkpoint of a bird on another grid is refused.
#include <gtest/gtest.h>

#include "flapsim/core/error.hpp"
#include "flapsim/coupling/step.hpp"
#include "flapsim/io/checkpoint.hpp"
#include "flapsim/vpm/solver.hpp"
#include "settled_bird.hpp"

namespace flapsim::coupling {
namespace {

io::CheckpointReader saved(const CoupledBird& b) {
  io::CheckpointWriter w("test", 0);
  b.save(w, "b/");
  return io::CheckpointReader::parse(w.bytes(), "test.bin");
}

TEST(CoupledBirdCheckpoint, RestoredBirdStepsOnBitIdentically) {
  CoupledBird a(test::tiny_options());
  for (int i = 0; i < 3; ++i) a.step();
  bird::GaitParams p = test::figure6();
  p.A_sX += 0.1, p.f = 4.2;
  a.set_gait_target(a.state().t, p);  // a C² blend under way at the checkpoint
  BodyMotion m;
  m.role[bird::kBodyX] = m.role[bird::kBodyZ] = multibody::Role::Free;
  a.set_body_motion(m);
  a.set_body_damping({1, 0, 1, 0, 0, 0});
  for (int i = 0; i < 2; ++i) a.step();
  const io::CheckpointReader r = saved(a);
  CoupledBird b(test::tiny_options());
  b.load(r, "b/");
  EXPECT_EQ(b.steps(), a.steps());
  for (int i = 0; i < 4; ++i) {
    const StepReport ra = a.step(), rb = b.step();
    // Exact equality: the same operations on the same bits (same thread count).
    EXPECT_EQ(ra.t, rb.t);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(ra.force_line[c], rb.force_line[c]) << "step " << i;
      EXPECT_EQ(ra.moment_cog[c], rb.moment_cog[c]);
      EXPECT_EQ(ra.x_cg[c], rb.x_cg[c]);
      EXPECT_EQ(ra.v_cg[c], rb.v_cg[c]);
    }
    EXPECT_EQ(ra.power, rb.power);
    EXPECT_EQ(ra.newton_iterations, rb.newton_iterations);
    EXPECT_EQ(ra.particles, rb.particles);
  }
  EXPECT_EQ(a.state().q, b.state().q);
  EXPECT_EQ(a.state().qd, b.state().qd);
  EXPECT_EQ(a.flow().particles().x[0], b.flow().particles().x[0]);
  EXPECT_EQ(a.flow().particles().alpha[2], b.flow().particles().alpha[2]);
  EXPECT_EQ(a.gait().target().f, 4.2);
  EXPECT_EQ(b.gait().target().f, 4.2);
}

TEST(CoupledBirdCheckpoint, CheckpointOfAnotherGridIsRefused) {
  CoupledBird a(test::tiny_options());
  a.step();
  const io::CheckpointReader r = saved(a);
  CoupledBird b(test::tiny_options(25));
  EXPECT_THROW(b.load(r, "b/"), InputError);
}

}  // namespace
}  // namespace flapsim::coupling
