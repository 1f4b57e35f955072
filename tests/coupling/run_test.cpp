// Tests of the coupled run (coupling/run.hpp) on a coarse grid: the period means are eq. 7 of
// the steps' loads, the CSV has one row per step with the control-volume force of every step
// but the first, the resolution reaches every part of the model.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "flapsim/core/error.hpp"
#include "flapsim/coupling/resolution.hpp"
#include "flapsim/coupling/run.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/polar/tabulated.hpp"
#include "settled_bird.hpp"

namespace flapsim::coupling {
namespace {

RunSpec coarse_spec() {
  RunSpec s;
  s.model.gait = test::figure6();
  // The shoulders at X = 0 of the domain, where its defaults expect the wings (as the
  // scenarios' body.x default).
  s.model.bird.body_lock[0] = -s.model.bird.anatomy.shoulder_B.x();
  const std::string d = std::string(FLAPSIM_SOURCE_DIR) + "/data/airfoils/";
  s.model.polar = std::make_shared<polar::TabulatedPolar>(
      polar::load_tabulated_polar({d + "as6092_Re100k_N9.pol", d + "as6092_Re140k_N9.pol",
                                   d + "as6092_Re180k_N9.pol", d + "as6092_Re250k_N9.pol"}));
  s.resolution.h = 0.1;  // coarse: speed, not accuracy
  s.resolution.cfl = 2.0;
  s.resolution.line_points = 9;
  s.domain.wake_periods = 0.3;
  s.domain.half_width = 1.1;  // the wing tips stay 3 h inside the grid
  s.domain.half_height = 1.0;
  s.periods = 1;
  s.output.full = false;
  return s;
}

constexpr double kGaitBlendTimeForTest = bird::kGaitBlendTime;  // s, one period at 4 Hz

std::string temp_dir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("flapsim_run_test_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

std::size_t csv_rows(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::size_t n = 0;
  while (std::getline(f, line)) ++n;
  return n - 1;  // header
}

TEST(Resolution, OneSpacingSetsEveryPart) {
  const RunSpec s = coarse_spec();
  const CouplingOptions o = apply(s.model, s.resolution, s.domain);
  EXPECT_EQ(o.vpm.grid.h, 0.1);
  EXPECT_EQ(o.vpm.eps_over_h, s.resolution.core_over_h);
  // dt divides the period and U0 dt / h does not exceed the CFL number.
  const long spp = steps_per_period(0.25, 15.0, s.resolution);
  EXPECT_NEAR(o.dt * spp, 0.25, 1e-15);
  EXPECT_LE(15.0 * o.dt / 0.1, s.resolution.cfl * (1 + 1e-12));
  EXPECT_GT(15.0 * (0.25 / (spp - 1)) / 0.1, s.resolution.cfl);
  EXPECT_LE(o.dt / o.mb_substeps, s.resolution.mb_dt_max);
  // The grid holds the bird, the wake to keep and the outflow zone.
  const double back =
      s.domain.wake_periods * 15.0 * 0.25 + s.domain.outflow_length + s.domain.bird_behind;
  EXPECT_LE(o.vpm.grid.origin.x(), -back + 1e-12);
  EXPECT_GE(o.vpm.grid.origin.x() + (o.vpm.grid.n[0] - 1) * 0.1, s.domain.front - 1e-12);
  RunSpec bad = s;
  bad.resolution.h = -1;
  EXPECT_THROW(apply(bad.model, bad.resolution, bad.domain), InputError);
}

// The default box (|Y| <= 0.85, |Z| <= 0.7 m) in the default domain (0.9, 0.75 m): at h = 5 cm
// it fits (the domain is unchanged); at 10 cm the grid grows by whole cells so that the box's
// low face has a node below it (half >= reach + h), exactly what BirdControlVolume checks.
TEST(Resolution, TheDomainGrowsToHoldTheControlVolumeBox) {
  const wake::Box box{Vec3(-0.65, -0.85, -0.7), Vec3(0.25, 0.85, 0.7)};
  const Domain d;
  const Domain d5 = holding_boxes(d, {box}, 0.05);
  EXPECT_EQ(d5.half_width, d.half_width);
  EXPECT_EQ(d5.half_height, d.half_height);
  const Domain d10 = holding_boxes(d, {box}, 0.1);
  EXPECT_NEAR(d10.half_width, 1.0, 1e-12);   // 0.85 + 0.1 = 0.95, rounded up to 10 cells
  EXPECT_NEAR(d10.half_height, 0.8, 1e-12);  // 0.7 + 0.1 = 0.8: whole cells already
  EXPECT_EQ(d10.front, d.front);
  for (const double h : {0.05, 0.07, 0.08, 0.1, 0.12, 0.15}) {
    const Domain g = holding_boxes(d, {box}, h);
    for (const double half : {g.half_width, g.half_height}) {
      const double reach = half == g.half_width ? 0.85 : 0.7;
      // the outward-snapped low face's node index, counted from the grid's first node at -half
      EXPECT_GE(std::floor((half - reach) / h + 1e-9), 1.0) << "h = " << h;
    }
  }
  EXPECT_EQ(holding_boxes(d, {}, 0.1).half_width, d.half_width);
}

TEST(RunCoupled, PeriodMeanIsTheMeanOfTheStepsAndEveryStepHasARow) {
  RunSpec s = coarse_spec();
  // Inside the coarse grid with a node to spare (it need not hold the lines whole here).
  s.diagnostics.cv_boxes.push_back({Vec3(-0.6, -0.75, -0.6), Vec3(0.2, 0.75, 0.6)});
  const std::string dir = temp_dir("cv");
  io::Output out(dir);
  io::Progress progress(false);
  const RunResult r = run_coupled(s, out, progress);
  ASSERT_EQ(r.status, Status::ok);
  ASSERT_EQ(r.periods.size(), 1u);
  ASSERT_EQ(r.steps, r.steps_per_period);
  // The loads hold over each step: eq. 7 is the plain mean of the steps' values. Tolerance:
  // round-off of ~40 terms summed in a different order (~1e-15), with margin; a wrong window
  // (one step more or less) would move the mean by ~|F| / 40, far above it.
  ASSERT_EQ(r.last.FX.size(), std::size_t(r.steps_per_period));
  const double mx = std::accumulate(r.last.FX.begin(), r.last.FX.end(), 0.0) / r.last.FX.size();
  const double mz = std::accumulate(r.last.FZ.begin(), r.last.FZ.end(), 0.0) / r.last.FZ.size();
  EXPECT_NEAR(r.periods[0].FX, mx, 1e-12 * std::abs(mz));
  EXPECT_NEAR(r.periods[0].FZ, mz, 1e-12 * std::abs(mz));
  // One CSV row per step, each with its control-volume force except the first (it needs the
  // sample before it): the extra closing step is not a row.
  EXPECT_EQ(csv_rows(dir + "/timeseries.csv"), std::size_t(r.steps));
  ASSERT_TRUE(r.has_cv);
  ASSERT_EQ(r.cv.periods.size(), 1u);
  EXPECT_EQ(r.cv.periods[0].n, r.steps - 1);
  ASSERT_EQ(r.last.FX_cv.size(), std::size_t(r.steps));
  EXPECT_TRUE(std::isnan(r.last.FX_cv.front()));
  for (std::size_t i = 1; i < r.last.FX_cv.size(); ++i) EXPECT_TRUE(std::isfinite(r.last.FX_cv[i]));
  EXPECT_GT(r.S, 0.0);
  EXPECT_NEAR(r.cbar, r.S / r.span, 1e-15);
}

TEST(RunCoupled, AControlVolumeInTheOutflowZoneIsBadInput) {
  RunSpec s = coarse_spec();
  s.diagnostics.cv_boxes.push_back({Vec3(-20, -0.85, -0.7), Vec3(0.2, 0.85, 0.7)});
  s.diagnostics.cv_where = "test.toml:3";
  io::Output out(temp_dir("bad_cv"));
  io::Progress progress(false);
  EXPECT_THROW(run_coupled(s, out, progress), InputError);
}

/// Largest change of any joint torque between consecutive steps (N m) over the steps [a, b) of
/// taus (one entry per step: both wings' six joints).
double max_torque_jump(const std::vector<std::array<std::array<double, 6>, 2>>& taus, long a,
                       long b) {
  double m = 0;
  for (long k = a + 1; k < b; ++k)
    for (int side = 0; side < 2; ++side)
      for (int j = 0; j < 6; ++j)
        m = std::max(m, std::abs(taus[k][side][j] - taus[k - 1][side][j]));
  return m;
}

/// Flies 3 periods; at the end of the 2nd the gait target changes (A_sX -5 deg, q0_sY +2 deg).
/// Returns the max torque jump of the 2nd period (steady flapping) and of the 3rd (the update).
std::array<double, 2> torque_jumps_across_an_update(double blend_time_s) {
  RunSpec s = coarse_spec();
  s.periods = 3;
  s.model.gait_blend_time = blend_time_s;
  io::Output out(temp_dir("gait_update"));
  io::Progress progress(false);
  CoupledRun run(s, out, progress);
  std::vector<std::array<std::array<double, 6>, 2>> taus;
  const long spp = run.steps_per_period();
  while (run.step()) {
    taus.push_back(run.bird().report().tau);
    if (run.steps_done() == 2 * spp) {
      bird::GaitParams g = run.gait_target();
      g.A_sX -= 5 * kDegToRad;
      g.q0_sY += 2 * kDegToRad;
      run.set_gait_target(g);
    }
  }
  EXPECT_EQ(run.result().status, Status::ok);
  EXPECT_EQ(run.periods_done(), 3);
  run.finish();
  if (taus.size() < std::size_t(3 * spp)) return {0.0, HUGE_VAL};  // a failed run fails the check
  // From the step before the update on, so that the first step of the new gait counts.
  return {max_torque_jump(taus, spp, 2 * spp), max_torque_jump(taus, 2 * spp - 1, 3 * spp)};
}

TEST(CoupledRun, AGaitUpdateBetweenPeriodsPutsNoStepIntoTheTorques) {
  // The blend (bird/gait.hpp) is C^2: q, q-dot and q-ddot stay continuous, so the inverse-
  // dynamics torques do too, and a step-to-step change is dt times their rate. The blend adds
  // to the joints' jerk at most 60 Delta / T_b^3 (the quintic's s''' peak): for Delta = 5 deg
  // over T_b = 0.25 s that is 330 rad/s^3 against the flapping's A omega^3 ~ 1.6e4 rad/s^3
  // (A_sX = 60 deg at 4 Hz; the elbow's share is the same ratio): ~2 %. The smaller amplitude
  // lowers the torques' rate. Bound: the steady period's largest jump + 5 % (the 2 % and the
  // period-to-period change of the flow's loads).
  const auto blended = torque_jumps_across_an_update(kGaitBlendTimeForTest);
  EXPECT_LE(blended[1], 1.05 * blended[0])
      << "steady " << blended[0] << " N m, across the update " << blended[1] << " N m";
  std::printf("torque jumps: steady period %.4g N m, across the update %.4g N m\n", blended[0],
              blended[1]);
}

}  // namespace
}  // namespace flapsim::coupling
