// Tests of formation flight (coupling/formation.hpp, the birds of CoupledRun) on a coarse grid:
// a formation of one bird is the single-bird run bit for bit; a leader with a follower two
// spans behind is nearly what it is alone; a follower directly behind the leader lifts more
// flapping in spatial anti-phase than in spatial phase (the leader's downwash); the order of
// the birds does not matter; placement, phase and domain; what a formation refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "flapsim/core/error.hpp"
#include "flapsim/coupling/formation.hpp"
#include "flapsim/coupling/run.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/polar/tabulated.hpp"
#include "settled_bird.hpp"

namespace flapsim::coupling {
namespace {

/// The coarse run of run_test.cpp (h = 10 cm, CFL 2, 9 line points: speed, not accuracy),
/// `periods` long.
RunSpec coarse_spec(int periods) {
  RunSpec s;
  s.model.gait = test::figure6();
  s.model.bird.body_lock[0] = -s.model.bird.anatomy.shoulder_B.x();
  const std::string d = std::string(FLAPSIM_SOURCE_DIR) + "/data/airfoils/";
  s.model.polar = std::make_shared<polar::TabulatedPolar>(
      polar::load_tabulated_polar({d + "as6092_Re100k_N9.pol", d + "as6092_Re140k_N9.pol",
                                   d + "as6092_Re180k_N9.pol", d + "as6092_Re250k_N9.pol"}));
  s.resolution.h = 0.1;
  s.resolution.cfl = 2.0;
  s.resolution.line_points = 9;
  s.domain.wake_periods = 0.3;
  s.domain.half_width = 1.1;
  s.domain.half_height = 1.0;
  s.periods = periods;
  s.output.full = false;
  return s;
}

std::string temp_dir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("flapsim_formation_test_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

std::string file_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

RunResult run_in(const RunSpec& s, const std::string& dir) {
  io::Output out(dir);
  io::Progress progress(false);
  return run_coupled(s, out, progress);
}

FormationBird bird(const std::string& name, double dx_m, double dy_m, double phase_rad) {
  return {name, Vec3(-dx_m, dy_m, 0.0), phase_rad};
}

constexpr double kU0 = 15.0, kF = 4.0;  // m/s, Hz: the model's defaults (figure 6's gait)

TEST(Formation, OneBirdIsTheSingleBirdRunBitForBit) {
  const RunSpec one = coarse_spec(1);
  RunSpec f = one;
  f.birds = {bird("leader", 0, 0, 0)};
  const std::string a = temp_dir("one_a"), b = temp_dir("one_b");
  const RunResult ra = run_in(one, a), rb = run_in(f, b);
  ASSERT_EQ(ra.status, Status::ok);
  ASSERT_EQ(rb.status, Status::ok);
  EXPECT_EQ(ra.grid_nodes, rb.grid_nodes);
  ASSERT_EQ(ra.periods.size(), rb.periods.size());
  EXPECT_EQ(ra.periods[0].FX, rb.periods[0].FX);  // exactly: the same operations
  EXPECT_EQ(ra.periods[0].FZ, rb.periods[0].FZ);
  EXPECT_EQ(ra.periods[0].MY, rb.periods[0].MY);
  EXPECT_EQ(ra.periods[0].P, rb.periods[0].P);
  EXPECT_EQ(file_text(a + "/timeseries.csv"), file_text(b + "/timeseries.csv"));
  ASSERT_EQ(rb.birds.size(), 1u);
  ASSERT_EQ(rb.birds[0].periods.size(), 1u);
  EXPECT_EQ(rb.birds[0].periods[0].FZ, ra.periods[0].FZ);
  EXPECT_EQ(rb.birds[0].samples[0], ra.steps);  // the line sample of every step of the period
}

// The follower's influence on a leader d = 2.5 m (two spans) ahead of it: its bound vortex
// (circulation Gamma ~ L / (rho U0 b) = 17 / (1.225 * 15 * 1.25) = 0.74 m^2/s over b = 1.25 m)
// induces at most Gamma b / (4 pi d^2) = 0.012 m/s there, an incidence of 8e-4 rad and, with
// the wing's lift slope of about 4.4 per rad (aspect ratio 7.5), a change of C_Z of 3.5e-3,
// 0.6 % of its 0.59. Tolerance: 1 % of |F| for the forces and of P for the power (that bound
// with margin; a fifth of ibis-fixed's 5 % resolution tolerance, so the leader's change is
// below the resolution error). Measured here: 0.13 % of |F| in F_Z, 0.02 % in P, 0.13 % in
// M_Y (the kind's default model: 0.15 % in F_Z, 0.04 % in P).
TEST(Formation, ALeaderIsNearlyUnaffectedByAFollowerTwoSpansBehind) {
  RunSpec s = coarse_spec(3);
  s.birds = {bird("leader", 0, 0, 0), bird("follower", 2.5, 0, 0)};
  const RunResult pair = run_in(s, temp_dir("far_pair"));
  RunSpec a = s;
  a.alone = 0;
  const RunResult alone = run_in(a, temp_dir("far_alone"));
  ASSERT_EQ(pair.status, Status::ok);
  ASSERT_EQ(alone.status, Status::ok);
  EXPECT_EQ(pair.grid_nodes, alone.grid_nodes);  // the same domain, sized for both
  ASSERT_EQ(pair.birds.size(), 2u);
  ASSERT_EQ(alone.birds.size(), 1u);
  const BirdPeriodMean& L = pair.birds[0].periods.back();
  const BirdPeriodMean& S = alone.birds[0].periods.back();
  const double F = std::hypot(S.FX, S.FZ);
  EXPECT_LT(std::abs(L.FZ - S.FZ), 0.01 * F);
  EXPECT_LT(std::abs(L.FX - S.FX), 0.01 * F);
  EXPECT_LT(std::abs(L.MY - S.MY), 0.01 * std::abs(S.MY));
  EXPECT_LT(std::abs(L.P - S.P), 0.01 * S.P);
  EXPECT_NE(L.FZ, S.FZ);  // the follower is there: the flows differ
  // The other bird's bound vorticity reached the leader's sample, and not the lone bird's.
  EXPECT_GT(pair.birds[0].u_other_bound[0][4].norm(), 0.0);
  EXPECT_EQ(alone.birds[0].u_other_bound[0][4].norm(), 0.0);
}

// A follower one span (1.25 m) directly behind the leader flies in its downwash. In spatial
// phase (lag 2 pi f dx / U0) its wings sweep where the leader's wings shed their vortex sheet a
// moment before, and meet its downwash through the downstroke; in spatial anti-phase (+ pi)
// they avoid part of it (Portugal et al. 2014: birds directly behind flap in anti-phase). With
// the gait fixed the follower's lift is the measure. Measured on this grid with the static
// polar (CouplingOptions' default): 12.71 N in anti-phase, 12.38 N in spatial phase (leader
// 13.28 N); the kind's default separation lag gives 16.59 and 14.90 N (formation_kind_test.sh).
// Tolerance: anti-phase lifts more by 1 % of the leader's lift, the bound on what another bird
// changes upstream (the test above), so the sign is the wake's and not a by-product of the
// coupling.
TEST(Formation, DirectlyBehindAntiPhaseLiftsMoreThanSpatialPhase) {
  const double dx = 1.25, phi = spatial_phase(dx, kF, kU0);
  RunSpec s = coarse_spec(3);
  s.birds = {bird("leader", 0, 0, 0), bird("follower", dx, 0, phi)};
  const RunResult in_phase = run_in(s, temp_dir("spatial"));
  s.birds[1].phase = phi + kPi;
  const RunResult anti = run_in(s, temp_dir("anti"));
  ASSERT_EQ(in_phase.status, Status::ok);
  ASSERT_EQ(anti.status, Status::ok);
  const double lift_in = -in_phase.birds[1].periods.back().FZ;
  const double lift_anti = -anti.birds[1].periods.back().FZ;
  const double lift_leader = -in_phase.birds[0].periods.back().FZ;
  EXPECT_GT(lift_anti - lift_in, 0.01 * lift_leader)
      << "spatial phase " << lift_in << " N, anti-phase " << lift_anti << " N";
}

// Every bird samples the others' bound vorticity of the previous step, so the order in which
// the birds step changes only the order of the sums (the particles' P2M): the same forces to
// round-off. Tolerance 1e-9 relative: round-off (1e-16 per operation) grown over 38 steps of
// a flow that amplifies differences little at this resolution (the kind's run agrees to its
// 12 printed digits); a bird seeing the other's new lines instead of the previous step's
// would change the forces by the lag of one step, about 1e-3.
TEST(Formation, TheOrderOfTheBirdsDoesNotMatter) {
  RunSpec s = coarse_spec(2);
  const double phi = spatial_phase(1.25, kF, kU0);
  s.birds = {bird("leader", 0, 0, 0), bird("follower", 1.25, 1.15, phi)};
  const RunResult a = run_in(s, temp_dir("order_a"));
  std::swap(s.birds[0], s.birds[1]);
  const RunResult b = run_in(s, temp_dir("order_b"));
  ASSERT_EQ(a.status, Status::ok);
  ASSERT_EQ(b.status, Status::ok);
  for (int k = 0; k < 2; ++k) {
    const BirdPeriodMean& x = a.birds[k].periods.back();
    const BirdPeriodMean& y = b.birds[1 - k].periods.back();
    const double F = std::hypot(x.FX, x.FZ);
    EXPECT_NEAR(x.FX, y.FX, 1e-9 * F);
    EXPECT_NEAR(x.FZ, y.FZ, 1e-9 * F);
    EXPECT_NEAR(x.P, y.P, 1e-9 * x.P);
  }
}

TEST(Formation, PlacementPhaseAndDomain) {
  const RunSpec s = coarse_spec(1);
  const FormationBird b = bird("f", 1.25, -0.5, 0.3);
  const CouplingOptions o = placed(s.model, b);
  EXPECT_EQ(o.bird.body_lock[bird::kBodyX], s.model.bird.body_lock[bird::kBodyX] - 1.25);
  EXPECT_EQ(o.bird.body_lock[bird::kBodyY], -0.5);
  for (std::size_t i = 0; i < o.relations.phase.size(); ++i)
    EXPECT_DOUBLE_EQ(o.relations.phase[i], s.model.relations.phase[i] - 0.3);
  // A lag of phase / omega: the spatial phase of one span at 15 m/s and 4 Hz is 120 deg.
  EXPECT_NEAR(spatial_phase(1.25, kF, kU0), 2 * kPi / 3, 1e-15);
  const Domain d = holding_birds(s.domain, {Vec3::Zero(), b.offset_D});
  EXPECT_EQ(d.bird_behind, s.domain.bird_behind + 1.25);
  EXPECT_EQ(d.half_width, s.domain.half_width + 0.5);
  EXPECT_EQ(d.front, s.domain.front);
  EXPECT_EQ(d.half_height, s.domain.half_height);
  const Domain same = holding_birds(s.domain, {Vec3::Zero()});
  EXPECT_EQ(same.front, s.domain.front);
  EXPECT_EQ(same.bird_behind, s.domain.bird_behind);
}

TEST(Formation, WhatAFormationRefusesIsBadInput) {
  RunSpec s = coarse_spec(1);
  s.birds = {bird("a", 0, 0, 0), bird("a", 2, 0, 0)};
  EXPECT_THROW(run_in(s, temp_dir("bad_names")), InputError);
  s.birds[1].name = "b";
  RunSpec cv = s;
  cv.diagnostics.cv_boxes.push_back({Vec3(-0.6, -0.75, -0.6), Vec3(0.2, 0.75, 0.6)});
  EXPECT_THROW(run_in(cv, temp_dir("bad_cv")), InputError);
  RunSpec ck = s;
  ck.output.checkpoint_every = 1;
  EXPECT_THROW(run_in(ck, temp_dir("bad_ck")), InputError);
  RunSpec al = s;
  al.alone = 2;
  EXPECT_THROW(run_in(al, temp_dir("bad_alone")), InputError);
}

}  // namespace
}  // namespace flapsim::coupling
