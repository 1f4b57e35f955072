// multibody benchmarks: one hybrid-dynamics evaluation (kinematics, loads, RNEA bias, CRBA,
// LDLT on the free block, driven torques, massless rates) and one RK4 step.
//  - Skeleton18: base (Tx Ty Tz Rz Ry Rx) free + two 6-joint arms prescribed, 18 coordinates.
//  - Skeleton18AllFree: same tree, all 18 coordinates free (18x18 solve).
//  - WithVanes: skeleton + 2x6 massless vanes with 2 first-order rotations each (42
//    coordinates), point springs between neighbouring flap tips and across, one load per flap.
// Anchor: MuJoCo 2.2.2 mj_forward on an 18-coordinate tree ~5 µs on this machine class.
// Targets: Skeleton18 <= 5 µs, WithVanes <= 10 µs.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#ifdef FLAPSIM_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

#include "flapsim/multibody/samples.hpp"
#include "two_arm_mjcf.hpp"

using namespace flapsim;
using namespace flapsim::multibody;

namespace {

struct Setup {
  samples::TwoArmTree tree;
  Data d;
  Loads loads;
  State s;
  VecX qdd;
  explicit Setup(samples::TwoArmTree t)
      : tree(std::move(t)),
        d(tree.model),
        loads(tree.model),
        s(tree.model),
        qdd(VecX::Zero(tree.model.nq)) {
    const Model& m = tree.model;
    std::mt19937 g(1);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int c = 0; c < m.nq; ++c) {
      s.q[c] = 0.4 * U(g);
      s.qd[c] = 2.0 * U(g);
      qdd[c] = 20.0 * U(g);
    }
    for (int f : tree.vane_frames) loads.add(f, Vec3(-0.1, 0, 0), Vec3(U(g), U(g), U(g)));
  }
};

void run_hybrid(benchmark::State& st, Setup& S) {
  const State saved = S.s;
  for (auto _ : st) {
    hybrid_dynamics(S.tree.model, S.s, S.qdd, S.loads, S.d);
    benchmark::DoNotOptimize(S.d.qdd.data());
    benchmark::ClobberMemory();
  }
  S.s = saved;
  st.counters["nq"] = S.tree.model.nq;
  st.counters["nfree"] = static_cast<double>(S.tree.model.free.size());
  st.counters["nmassless"] = static_cast<double>(S.tree.model.massless.size());
}

void BM_HybridSkeleton18(benchmark::State& st) {
  Setup S(samples::two_arm_tree(false));
  run_hybrid(st, S);
}
void BM_HybridSkeleton18AllFree(benchmark::State& st) {
  Setup S(samples::two_arm_tree(true));
  run_hybrid(st, S);
}
void BM_HybridWithVanes(benchmark::State& st) {
  Setup S(samples::two_arm_tree(false, 6));
  run_hybrid(st, S);
}
void BM_AbaSkeleton18AllFree(benchmark::State& st) {
  Setup S(samples::two_arm_tree(true));
  for (auto _ : st) {
    forward_dynamics_aba(S.tree.model, S.s.q, S.s.qd, S.loads, S.d);
    benchmark::DoNotOptimize(S.d.qdd.data());
  }
}
void BM_RneaSkeleton18(benchmark::State& st) {
  Setup S(samples::two_arm_tree(false));
  for (auto _ : st) {
    rnea(S.tree.model, S.s.q, S.s.qd, S.qdd, S.loads, S.d);
    benchmark::DoNotOptimize(S.d.tau.data());
  }
}
void BM_CrbaSkeleton18(benchmark::State& st) {
  Setup S(samples::two_arm_tree(false));
  for (auto _ : st) {
    crba(S.tree.model, S.s.q, S.d);
    benchmark::DoNotOptimize(S.d.M.data());
  }
}
void BM_Rk4StepWithVanes(benchmark::State& st) {
  Setup S(samples::two_arm_tree(false, 6));
  const PrescribedMotion motion = samples::arm_motion(S.tree, 0.2, 0.6, 4.0);
  Integrator integ(S.tree.model);
  const State saved = S.s;
  for (auto _ : st) {
    integ.step_rk4(S.tree.model, motion, S.loads, 1e-4, S.s, S.d);
    benchmark::DoNotOptimize(S.s.q.data());
    st.PauseTiming();
    S.s = saved;
    st.ResumeTiming();
  }
}

#ifdef FLAPSIM_HAVE_MUJOCO
// The same 18-coordinate tree in MJCF (slides X Y Z and hinges Z Y X on the base; shoulder
// hinges Y X Z, elbow Z, wrist Y Z; explicit inertials, no geoms so no collision work), loaded
// from a temporary file; mj_forward at a random state (all joints free, as MuJoCo has no
// prescribed joints: compare with BM_HybridSkeleton18AllFree).
void BM_MujocoForwardSkeleton18(benchmark::State& st) {
  const std::string path = "/tmp/flapsim_multibody_bench_two_arm.xml";
  std::ofstream(path) << samples::two_arm_mjcf();
  char err[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  std::remove(path.c_str());
  if (!m) {
    st.SkipWithError(err);
    return;
  }
  mjData* d = mj_makeData(m);
  std::mt19937 g(1);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = 0.4 * U(g);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 2.0 * U(g);
  for (auto _ : st) {
    mj_forward(m, d);
    benchmark::DoNotOptimize(d->qacc);
  }
  st.counters["nq"] = m->nq;
  mj_deleteData(d);
  mj_deleteModel(m);
}
#endif

}  // namespace

BENCHMARK(BM_HybridSkeleton18)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HybridSkeleton18AllFree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HybridWithVanes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AbaSkeleton18AllFree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RneaSkeleton18)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CrbaSkeleton18)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Rk4StepWithVanes)->Unit(benchmark::kMicrosecond);
#ifdef FLAPSIM_HAVE_MUJOCO
BENCHMARK(BM_MujocoForwardSkeleton18)->Unit(benchmark::kMicrosecond);
#endif
BENCHMARK_MAIN();
