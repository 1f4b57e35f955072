// Cross-check against MuJoCo 2.2.2 (Debian libmujoco-dev): the exported MJCF, loaded by
// MuJoCo, has the same mass matrix and bias forces (Coriolis, centrifugal, gravity) as our
// tree at random states. qpos = q by construction (mjcf.hpp), so the matrices compare entry
// by entry.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "flapsim/bird/mjcf.hpp"
#include "flapsim/multibody/dynamics.hpp"

namespace fb = flapsim::bird;
namespace mb = flapsim::multibody;
using flapsim::VecX;

namespace {
mjModel* load(const std::string& xml) {
  const auto path = std::filesystem::temp_directory_path() / "flapsim_bird_mjcf_test.xml";
  std::ofstream(path) << xml;
  char err[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  std::filesystem::remove(path);
  EXPECT_NE(m, nullptr) << err;
  return m;
}
}  // namespace

TEST(MujocoCrossCheck, MassMatrixAndBiasForcesMatch) {
  fb::BirdSpec spec;
  spec.feathers = false;
  spec.body_role.fill(mb::Role::Free);
  spec.gravity_I = flapsim::Vec3(0, 0, 9.81);
  const fb::Bird b = fb::build_bird(spec);
  mjModel* m = load(fb::to_mjcf(b));
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->nv, b.model.nq);
  mjData* d = mj_makeData(m);
  mb::Data data(b.model);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<mjtNum> M(m->nv * m->nv);
  double worst_M = 0, worst_b = 0;
  for (int trial = 0; trial < 5; ++trial) {
    VecX q(b.model.nq), qd(b.model.nq);
    for (int i = 0; i < b.model.nq; ++i) {
      q[i] = u(rng);
      qd[i] = 3 * u(rng);
      d->qpos[i] = q[i];
      d->qvel[i] = qd[i];
    }
    mj_forward(m, d);
    mj_fullM(m, M.data(), d->qM);
    mb::crba(b.model, q, data);
    // h − Q with q̈ = 0: Coriolis/centrifugal and gravity = MuJoCo's qfrc_bias.
    mb::rnea(b.model, q, qd, VecX::Zero(b.model.nq), mb::Loads(b.model), data);
    const double Mscale = data.M.cwiseAbs().maxCoeff();
    const double bscale = data.tau.cwiseAbs().maxCoeff();
    for (int i = 0; i < m->nv; ++i) {
      for (int j = 0; j < m->nv; ++j)
        // Two O(n) recursions in double precision: agreement to ~1e-15 relative; 1e-12.
        EXPECT_NEAR(M[i * m->nv + j], data.M(i, j), 1e-12 * Mscale) << i << "," << j;
      EXPECT_NEAR(d->qfrc_bias[i], data.tau[i], 1e-12 * bscale) << i;
      worst_b = std::max(worst_b, std::abs(d->qfrc_bias[i] - data.tau[i]) / bscale);
      for (int j = 0; j < m->nv; ++j)
        worst_M = std::max(worst_M, std::abs(M[i * m->nv + j] - data.M(i, j)) / Mscale);
    }
  }
  std::printf("max relative difference: M %.2e, bias %.2e\n", worst_M, worst_b);
  mj_deleteData(d);
  mj_deleteModel(m);
}
