// Tests of the bird-flow coupling (coupling/step.hpp, coupling/wing_geometry.hpp) on the real
// ibis (bird::build_bird with feathers, figure-6 gait) and a tiny VPM grid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "flapsim/core/error.hpp"
#include "flapsim/coupling/step.hpp"
#include "flapsim/multibody/kinematics.hpp"
#include "flapsim/polar/tabulated.hpp"
#include "flapsim/vpm/solver.hpp"
#include "settled_bird.hpp"

namespace flapsim::coupling {
namespace {

namespace fb = flapsim::bird;

using test::figure6;

using test::tiny_options;

TEST(CoupledStep, RunsStepsWithFiniteForcesAndLift) {
  CoupledBird c(tiny_options());
  StepReport r;
  for (int i = 0; i < 4; ++i) r = c.step();
  ASSERT_EQ(r.status, Status::ok);
  for (int a = 0; a < 3; ++a) EXPECT_TRUE(std::isfinite(r.force_line[a]));
  EXPECT_TRUE(std::isfinite(r.power));
  // Near mid-downstroke the wings lift (Z down: F_Z < 0) by a sizeable fraction of the weight
  // (11.8 N): the paper's lifting-line lift peaks well above it (figure 14).
  EXPECT_LT(r.force_line.z(), -2.0);
  // Symmetric gait, symmetric wings: the side forces of the two wings cancel (to the
  // extraction and Newton tolerances, far below 1e-6 N).
  EXPECT_NEAR(r.force_wing[0].y(), -r.force_wing[1].y(), 1e-6 * r.force_line.norm());
  EXPECT_NEAR(r.force_wing[0].z(), r.force_wing[1].z(), 1e-6 * r.force_line.norm());
  EXPECT_GT(r.particles, 0u);
  EXPECT_EQ(c.steps(), 4);
}

// The extraction changes its tangent baseline on a few upstroke poses (20 points, step T/75:
// t/T ~ 0.49 and 0.68), and its line then jumps along the wing: the paper's finite differences
// of the line points read the jump as a velocity (it blew up a 2.22 cm run). The contour's
// motion under the sections (geometry::contour_motion, the default) does not. Measured by the
// second difference in time of each point's velocity, max_k |v_n - (v_n-1 + v_n+1)/2|, at the
// three steps around a switch against the largest elsewhere in the run (the smooth motion's
// own, ~ the wing's acceleration times dt, and the feathers' response).
TEST(CoupledStep, TangentBaselineSwitchIsNotAVelocityJump) {
  auto run = [](bool contour, double& at_switch, double& elsewhere) {
    CouplingOptions o = tiny_options();
    o.line_points = 20;  // the run's: the switches happen at this count
    o.dt = 0.25 / 75;    // the run's default step
    o.contour_velocities = contour;
    CoupledBird c(o);
    std::vector<std::vector<Vec3>> v;
    std::vector<int> switched;
    for (int i = 0; i < 56; ++i) {  // to t/T = 0.75: both upstroke switches
      const StepReport& r = c.step();
      if (r.status != Status::ok) return -1;
      std::vector<Vec3> vi;
      for (const auto& L : c.lines())
        for (const auto& q : L.geometry) vi.push_back(q.v);
      v.push_back(vi);
      switched.push_back(r.extraction_baseline_switches);
    }
    at_switch = elsewhere = 0;
    int n = 0;
    for (std::size_t i = 1; i + 1 < v.size(); ++i) {
      double d = 0;
      for (std::size_t k = 0; k < v[i].size(); ++k)
        d = std::max(d, (v[i][k] - 0.5 * (v[i - 1][k] + v[i + 1][k])).norm());
      const bool near = switched[i - 1] > 0 || switched[i] > 0 || switched[i + 1] > 0;
      (near ? at_switch : elsewhere) = std::max(near ? at_switch : elsewhere, d);
      n += switched[i];
    }
    return n;
  };
  double fd_switch = 0, fd_else = 0, ct_switch = 0, ct_else = 0;
  const int n_fd = run(false, fd_switch, fd_else), n_ct = run(true, ct_switch, ct_else);
  std::printf("line FD: %d switches, %.3f at / %.3f elsewhere; contour: %d, %.3f / %.3f m/s\n",
              n_fd, fd_switch, fd_else, n_ct, ct_switch, ct_else);
  ASSERT_GT(n_fd, 0) << "no baseline switch: the test does not test the velocities there";
  ASSERT_GT(n_ct, 0);
  // Measured (both runs converge every step): line points 32 m/s next to a switch against 0.68
  // elsewhere (the root point jumps ~10 cm along the root closure: 10 cm / dt); contour 1.4
  // against 0.38: what is left is real, the point itself moved to where the wing moves
  // differently (near the root the trailing edge's speed grows from 0 at the body to the s4
  // tip's). Factors of ten from the measured 47 and 0.044 (the schemes' difference is not
  // subtle): the line points jump ...
  EXPECT_GT(fd_switch, 10 * fd_else);
  // ... the contour removes more than 90 % of it ...
  EXPECT_LT(ct_switch, 0.1 * fd_switch);
  // ... and is no rougher than the line points anywhere else (measured 0.38 vs 0.68).
  EXPECT_LE(ct_else, fd_else);
}

TEST(CoupledStep, ForceTransferPreservesForceAndMomentThroughTheChain) {
  CoupledBird c(tiny_options());
  c.step();
  c.step();
  // Line totals: sum of point forces and moments, about two points.
  for (const Vec3& o : {Vec3(0, 0, 0), Vec3(0.3, -1.2, 0.7)}) {
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    for (const auto& L : c.lines())
      for (std::size_t k = 0; k < L.geometry.size(); ++k) {
        F += L.result.points[k].force;
        M += (L.geometry[k].x - o).cross(L.result.points[k].force) + L.result.points[k].moment;
      }
    // Applied loads minus the body drag (the last point load, at the CoG).
    multibody::Loads feathers = c.loads();
    feathers.points.pop_back();
    Vec3 Ff, Mf;
    total_load(feathers, c.data_at_lines(), o, Ff, Mf);
    const double fs = F.norm(), ms = M.norm() + fs * 1.0;
    EXPECT_LT((Ff - F).norm(), 1e-12 * fs);  // round-off only
    EXPECT_LT((Mf - M).norm(), 1e-12 * ms);
  }
}

TEST(CoupledStep, BodyDragAt15msIsThePapers) {
  CoupledBird c(tiny_options());
  const StepReport& r = c.step();
  // Eq. 5: 0.291 * 0.5 * 1.225 * 15^2 * 9.19e-3 = 0.3685 N; the paper quotes 0.369 N (3 digits).
  EXPECT_NEAR(r.drag_body.norm(), 0.369, 0.0005);
  EXPECT_LT(r.drag_body.x(), 0.0);  // along the air's velocity relative to the body (-X)
  EXPECT_NEAR(r.drag_body.y(), 0.0, 1e-15);
  EXPECT_NEAR(r.drag_body.z(), 0.0, 1e-15);
}

// A bird outside the flow grid (here: held 0.7 m below the origin, the grid ends at 0.9 m and
// the margin is 3h = 0.3 m) is reported, not crashed on: status left_domain, nothing advanced.
TEST(CoupledStep, BirdOutsideTheGridIsReportedNotThrown) {
  CouplingOptions o = tiny_options();
  o.bird.body_lock[fb::kBodyZ] = 0.7;
  CoupledBird c(o);
  StepReport r;
  ASSERT_NO_THROW(r = c.step());
  EXPECT_EQ(r.status, Status::left_domain);
  EXPECT_NE(r.status_detail.find("step 0"), std::string::npos);
  EXPECT_EQ(c.steps(), 0);
}

// Real bird, many poses over a period (gait only, feathers settled at t = 0 and held): the
// extracted line is orthogonal to the chord and at the quarter chord at every point.
TEST(WingGeometry, ExtractionInvariantsOverAPeriodOfTheRealBird) {
  test::SettledBird sb;
  const fb::Bird& b = sb.b;
  const multibody::State& s = sb.s;
  const multibody::Data& d = sb.d;
  int fallbacks = 0;
  for (int k = 0; k < 16; ++k) {
    sb.at(k * 0.25 / 16);
    for (int side = 0; side < 2; ++side) {
      ExtractionStats st;
      const auto L = extract_wing_line(b, d, s.q, side, 24, nullptr, &st);
      fallbacks += st.fallback;
      // Tolerances: the extraction's own (1e-10 on |chord . line| before the twist, which
      // rotates the chord about the line and so keeps it orthogonal to round-off) and
      // round-off on the quarter point (m, wing scale 0.7 m).
      // The re-projected fallback is orthogonal too but not on the converged sections.
      if (!st.fallback) {
        EXPECT_LE(L.max_residual, 1e-10);
      }
      for (const auto& p : L.points) {
        EXPECT_LT(std::abs(p.chord_dir.dot(p.line_dir)), 1e-9) << "pose " << k;
        if (st.fallback) continue;
        EXPECT_LT((p.position - (p.leading + 0.25 * (p.trailing - p.leading))).norm(), 1e-12);
        EXPECT_NEAR(p.chord, (p.trailing - p.leading).norm(), 1e-12);
      }
      // Solver geometry: valid for liftingline (throws otherwise), up = -Z-ish on both wings
      // at mid-downstroke (flat wing, up is -Z in frame I).
      std::vector<geometry::PointMotion> m(L.points.size(), {Vec3::Zero(), Vec3::Zero()});
      const auto G = to_line_geometry(L, m, side);
      EXPECT_NO_THROW(liftingline::check_geometry(G, side ? "left" : "right"));
      if (k == 0) {
        EXPECT_LT(G[G.size() / 2].e_up.z(), -0.8);
      }
    }
  }
  // Cold starts on 32 wing poses at 24 points: measured 4 fallbacks (2 poses, both wings;
  // docs/coupling.md); more would mean the extraction got worse.
  EXPECT_LE(fallbacks, 4);
}

// The wing area does not depend on the number of line points beyond the discretisation of
// the trapezoid rule (chord varies smoothly except at the wrist): 24 vs 48 points within 2 %.
TEST(WingGeometry, AreaIndependentOfPointCount) {
  test::SettledBird sb;
  const fb::Bird& b = sb.b;
  const multibody::State& s = sb.s;
  const multibody::Data& d = sb.d;
  sb.at(0.0);
  auto area = [&](int n) {
    const auto L = extract_wing_line(b, d, s.q, 0, n, nullptr);
    std::vector<geometry::PointMotion> m(L.points.size(), {Vec3::Zero(), Vec3::Zero()});
    const auto G = to_line_geometry(L, m, 0);
    const auto w = liftingline::span_weights(G);
    double S = 0;
    for (std::size_t k = 0; k < w.size(); ++k) S += G[k].chord * w[k];
    return S;
  };
  const double s24 = area(24), s48 = area(48);
  EXPECT_NEAR(s24 / s48, 1.0, 0.02);
  EXPECT_GT(s48, 0.05);  // an ibis wing is ~0.1 m^2 (span 1.4 m, chord ~0.15 m)
}

// The root section of geometry::extract_lifting_line pivots on the shoulder (d_0 > 0) or on the
// trailing root point (d_0 < 0); from the first guess d_0 = 0 the solver only sees the first
// branch. Cold extractions (tangent baseline 1, 20 points) of the right wing over a period of
// the figure-6 gait, t = -T/75 (the pose before the run's first step) to 74 T/75: the root
// retries must converge strictly more poses, never lose a pose that converges without them, and
// converge the run's first pose (its fallback line was ~1 cm off and gave the first step ~3 m/s
// of spurious velocity). The poses that still fail are upstroke poses whose second section
// would need a leading edge inboard of the shoulder (docs/coupling.md); the run re-projects its
// previous line there.
TEST(WingGeometry, RootRetriesConvergeMorePoses) {
  test::SettledBird sb(figure6(), {}, -1.0);
  const fb::Bird& b = sb.b;
  const multibody::State& s = sb.s;
  const multibody::Data& d = sb.d;
  int fail_without = 0, fail_with = 0;
  for (int i = -1; i < 75; ++i) {
    sb.at(i * 0.25 / 75);
    const auto contour = geometry::build_wing_contour(wing_points(b, d, 0));
    auto o = extraction_options(b, d, s.q, 0, 20, nullptr);
    bool ok_with = true, ok_without = true;
    try {
      const auto L = geometry::extract_lifting_line(contour, o);
      EXPECT_LE(L.max_residual, o.tolerance);
    } catch (const RunError&) {
      ok_with = false;
    }
    o.root_start = 0.0;
    try {
      geometry::extract_lifting_line(contour, o);
    } catch (const RunError&) {
      ok_without = false;
    }
    fail_with += !ok_with;
    fail_without += !ok_without;
    EXPECT_TRUE(ok_with || !ok_without) << "pose " << i << ": the retries lost a converged line";
    if (i == -1) {
      EXPECT_TRUE(ok_with) << "the run's first pose (t = -T/75)";
    }
  }
  EXPECT_GT(fail_without, fail_with);
}

// The coupled loop's extraction chain over a period (warm start from the previous step, as
// CoupledBird does, feathers as settled): lines of different tangent baselines differ by up to
// ~7 mm, so every change of baseline shows in the finite-difference velocities. Starting with
// the previous step's baseline (sticky) must change it only when that baseline fails (its two
// attempts, warm and cold, used up), and so no more often than always starting with 1 chord.
TEST(WingGeometry, StickyBaselineChangesOnlyWhenItMust) {
  test::SettledBird sb(figure6(), {}, -1.0);
  const fb::Bird& b = sb.b;
  const multibody::State& s = sb.s;
  const multibody::Data& d = sb.d;
  auto switches = [&](bool sticky) {
    geometry::LiftingLine prev;
    double tb = 1.0;
    int n = 0;
    for (int i = -1; i < 75; ++i) {
      sb.at(i * 0.25 / 75);
      ExtractionStats st;
      const auto L =
          extract_wing_line(b, d, s.q, 0, 20, i < 0 ? nullptr : &prev, &st, sticky ? tb : 1.0);
      if (i >= 0 && st.tangent_baseline != tb) {
        ++n;
        if (sticky) {
          EXPECT_GT(st.attempts, 2) << "step " << i << ": switched although the baseline held";
        }
      }
      if (st.tangent_baseline >= 0) tb = st.tangent_baseline;
      prev = L;
    }
    return n;
  };
  const int plain = switches(false), sticky = switches(true);
  std::printf("baseline switches over a period: %d (1 chord first), %d (sticky)\n", plain, sticky);
  EXPECT_LE(sticky, plain);
}

}  // namespace
}  // namespace flapsim::coupling
