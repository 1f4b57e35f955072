// Cross-check against MuJoCo 2.2.2 (Debian libmujoco-dev), an independent implementation: the
// 18-coordinate two-arm tree, all coordinates free, gravity on, at random states. MuJoCo's
// qpos/qvel for these slide and hinge joints are the engine's q/q̇ (same order, same axes).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include <mujoco/mujoco.h>

#include "test_util.hpp"
#include "two_arm_mjcf.hpp"

using namespace flapsim;
using namespace flapsim::multibody;

// Both compute M and q̈ in double precision from the same inertias (printed with 17 digits):
// M agrees to round-off (1e-12 relative to ‖M‖); q̈ to cond·eps, where the scaled condition
// number is ~1e4 at these states (|q| <= 1 rad, away from the shoulder singularity) and
// MuJoCo's factorisation is its own: tolerance 1e-10 relative to ‖q̈‖ (measured ~3e-13).
TEST(MultibodyMuJoCo, MassMatrixAndForwardDynamicsAgree) {
  const std::string path = testing::TempDir() + "flapsim_two_arm.xml";
  std::ofstream(path) << samples::two_arm_mjcf();
  char err[1000] = "";
  mjModel* mm = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  std::remove(path.c_str());
  ASSERT_NE(mm, nullptr) << err;
  mjData* md = mj_makeData(mm);
  const auto t = samples::two_arm_tree(true);
  const Model& m = t.model;
  ASSERT_EQ(mm->nq, m.nq);
  ASSERT_EQ(mm->nv, m.nq);
  Data d(m);
  Loads L(m);
  MatX Mmj(m.nq, m.nq);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const VecX q = samples::random_vec(m.nq, seed, 1.0),
               qd = samples::random_vec(m.nq, seed + 9, 3.0);
    for (int i = 0; i < m.nq; ++i) md->qpos[i] = q[i], md->qvel[i] = qd[i];
    mj_forward(mm, md);
    std::vector<mjtNum> dense(m.nq * m.nq);
    mj_fullM(mm, dense.data(), md->qM);
    for (int i = 0; i < m.nq; ++i)
      for (int j = 0; j < m.nq; ++j) Mmj(i, j) = dense[i * m.nq + j];
    crba(m, q, d);
    EXPECT_LT((d.M - Mmj).norm(), 1e-12 * Mmj.norm()) << "seed " << seed;
    forward_dynamics_aba(m, q, qd, L, d);
    VecX qacc(m.nq);
    for (int i = 0; i < m.nq; ++i) qacc[i] = md->qacc[i];
    EXPECT_LT((d.qdd - qacc).norm(), 1e-10 * qacc.norm()) << "seed " << seed;
    RecordProperty(("qacc_rel_diff_" + std::to_string(seed)).c_str(),
                   samples::sci((d.qdd - qacc).norm() / qacc.norm()));
  }
  mj_deleteData(md);
  mj_deleteModel(mm);
}
