// CoupledBird::save / load (coupling/checkpoint.hpp): a bird restored from a checkpoint of
// another, built from the same options, steps on bit-identically, with a gait transition under
// way and its body freed; a checkpoint of a bird on another grid is refused. The controllers of
// the free flight (control/) restored from their saved states update exactly as the originals.
#include <gtest/gtest.h>

#include "flapsim/control/longitudinal.hpp"
#include "flapsim/control/trim_controller.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/coupling/checkpoint.hpp"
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

/// The values of x written through an Archive and read back into y.
template <class T>
void round_trip(T& x, T& y) {
  Archive w;
  visit(w, x);
  Archive r(w.values(), "test");
  visit(r, y);
  r.done();
}

MatX test_S() {
  MatX S(3, 4);
  S << -1.66, -0.003, -0.065, 0.22, -0.09, -0.066, 0.078, -0.0074, 0.053, -0.025, 0.035, -0.055;
  return S * 57.29577951308232;  // per rad
}

TEST(ControllerCheckpoint, RestoredLoopsUpdateExactlyAsTheOriginal) {
  VecX q_eq(4);
  q_eq << 0.05, 0.07, 0.43, 0.52;
  control::LongitudinalModel m = control::longitudinal_model(test_S(), q_eq, 1.2, 0.03, 0.8, 1.3);
  control::LongitudinalController a(m);
  for (int k = 0; k < 3; ++k) a.update({0, 0.1 * k, 0}, {0.02 * k, -0.01, 0.003 * k}, 0.25);
  control::LongitudinalModel m2;
  round_trip(m, m2);
  control::LongitudinalController::State s = a.state(), s2;
  round_trip(s, s2);
  control::LongitudinalController b(m2);
  b.restore(s2);
  for (int k = 0; k < 3; ++k) {
    const control::LongitudinalState ref{0, 0.3, 0.01}, meas{0.01 * k, 0.2, -0.002 * k};
    EXPECT_EQ(a.update(ref, meas, 0.25), b.update(ref, meas, 0.25)) << "update " << k;
    EXPECT_EQ(a.force_demand(), b.force_demand());
  }
}

TEST(ControllerCheckpoint, RestoredTrimControllerCorrectsExactlyAsTheOriginal) {
  control::TrimControllerOptions o;
  o.tolerance = VecX::Constant(3, 0.01);
  VecX target(3), q(4), F(3);
  target << -11.8, 0.4, 0;
  q << 0.05, 0.07, 0.43, 0.52;
  F << -12.5, 0.1, 0.02;
  control::TrimController a(test_S(), 1, target, o), b(test_S(), 1, target, o);
  q = a.correct(q, F);
  F << -12.0, 0.3, 0.01;
  q = a.correct(q, F);  // a Broyden update
  control::TrimController::State s = a.state(), s2;
  round_trip(s, s2);
  b.restore(s2);
  EXPECT_EQ(b.broyden_updates(), 1);
  F << -11.9, 0.35, 0.004;
  EXPECT_EQ(a.correct(q, F), b.correct(q, F));
  EXPECT_EQ(a.jacobian(), b.jacobian());
  control::TrimControllerOptions o2;  // a controller of two outputs and three parameters
  o2.tolerance = VecX::Constant(2, 0.01);
  control::TrimController c(test_S().topLeftCorner(2, 3), 0, VecX::Zero(2), o2);
  EXPECT_THROW(c.restore(s2), std::invalid_argument);
}

}  // namespace
}  // namespace flapsim::coupling
