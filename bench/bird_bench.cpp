// bird benchmarks: one hybrid-dynamics evaluation of the bird built by bird::build_bird with
// the appendix A anatomy, at the gait state of fig. 6 a quarter period in (wings half folded,
// feathers settled), body free (6 coordinates solved, 12 wing joints prescribed):
//  - Rigid: skeleton only, 18 coordinates (body 6 + 2 x 6 wing joints).
//  - Whole: with the feathers, 42 coordinates (+ 2 x 6 feathers x 2 massless rotations) and 13
//    tendons, one aerodynamic-like load per feather (as the coupling will apply).
// Anchor: MuJoCo 2.2.2 mj_forward on the same 18-coordinate tree ~5 µs on this machine class.
// Targets: Rigid <= 5 µs, Whole <= 10 µs (docs/PERFORMANCE.md, "Bird").
#include <benchmark/benchmark.h>

#include "flapsim/bird/bird.hpp"
#include "flapsim/multibody/dynamics.hpp"

using namespace flapsim;
namespace fb = flapsim::bird;
namespace mb = flapsim::multibody;

namespace {

struct Setup {
  fb::Bird b;
  fb::Gait gait;
  mb::State s;
  mb::Data d;
  mb::Loads loads;
  VecX qdd;
  explicit Setup(bool feathers)
      : b(make(feathers)),
        gait(fb::GaitParams{5 * kDegToRad, 2 * kDegToRad, 60 * kDegToRad, 30 * kDegToRad, 4.0}),
        s(b.model),
        d(b.model),
        loads(b.model),
        qdd(VecX::Zero(b.model.nq)) {
    s.t = 0.0625;
    fb::gait_motion(b, gait, gait)(s.t, s.q, s.qd, qdd);
    for (int k = 0; k < 6; ++k) s.qd[b.body_coord[k]] = 0.1 * (k + 1);
    if (feathers) {
      fb::settle_feathers(b, s);
      for (int side = 0; side < 2; ++side)
        for (const fb::FeatherIndex& f : b.wing[side].feather)
          loads.add(f.frame, 0.5 * f.tip_frame, Vec3(0.1, 0.0, -0.5), Vec3(0.0, 0.01, 0.0));
    }
  }
  static fb::Bird make(bool feathers) {
    fb::BirdSpec spec;
    spec.feathers = feathers;
    spec.body_role.fill(mb::Role::Free);
    return fb::build_bird(spec);
  }
};

void run_hybrid(benchmark::State& st, bool feathers) {
  Setup S(feathers);
  for (auto _ : st) {
    mb::hybrid_dynamics(S.b.model, S.s, S.qdd, S.loads, S.d);
    benchmark::DoNotOptimize(S.d.qdd.data());
    benchmark::ClobberMemory();
  }
  st.counters["nq"] = S.b.model.nq;
  st.counters["nfree"] = static_cast<double>(S.b.model.free.size());
  st.counters["nmassless"] = static_cast<double>(S.b.model.massless.size());
}

void BM_BirdHybridRigid18(benchmark::State& st) { run_hybrid(st, false); }
void BM_BirdHybridWhole42(benchmark::State& st) { run_hybrid(st, true); }

void BM_BirdRk4StepWhole42(benchmark::State& st) {
  Setup S(true);
  mb::Integrator integ(S.b.model);
  const mb::PrescribedMotion motion = fb::gait_motion(S.b, S.gait, S.gait);
  const mb::State saved = S.s;
  const double dt = 0.25 / 400;
  long n = 0;
  for (auto _ : st) {
    integ.step_rk4(S.b.model, motion, S.loads, dt, S.s, S.d);
    benchmark::DoNotOptimize(S.s.q.data());
    if (++n % 400 == 0) S.s = saved;  // stay within one period of the gait
  }
}

void BM_GaitMotion(benchmark::State& st) {
  fb::Gait g(fb::GaitParams{5 * kDegToRad, 2 * kDegToRad, 60 * kDegToRad, 30 * kDegToRad, 4.0});
  g.set_target(0.1,
               fb::GaitParams{6 * kDegToRad, 3 * kDegToRad, 55 * kDegToRad, 28 * kDegToRad, 4.0});
  double t = 0.1;
  for (auto _ : st) {
    benchmark::DoNotOptimize(g.motion(t));
    t += 1e-6;
  }
}

}  // namespace

BENCHMARK(BM_BirdHybridRigid18);
BENCHMARK(BM_BirdHybridWhole42);
BENCHMARK(BM_BirdRk4StepWhole42);
BENCHMARK(BM_GaitMotion);
BENCHMARK_MAIN();
