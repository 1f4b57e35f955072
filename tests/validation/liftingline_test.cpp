// The drivers of the lifting-line validation cases (validation/wing_*.hpp) and their scenario
// kinds through the command line, in-process: run labels, bad input rejected before anything
// runs (exit 2), and properties of a short, coarse wing run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "flapsim/app/cli.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/validation/wing_cases.hpp"

using namespace flapsim;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

struct Cli {
  int code;
  std::string out, err;
};

Cli cli(std::vector<std::string> args) {
  args.insert(args.begin(), "flapsim");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int code = app::main(static_cast<int>(argv.size()), argv.data());
  return {code, testing::internal::GetCapturedStdout(), testing::internal::GetCapturedStderr()};
}

fs::path tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("flapsim_liftingline_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write_file(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
  return p.string();
}

/// Files the run itself wrote (time series, VTK): everything but the app's summary and
/// resolved scenario.
std::vector<std::string> run_files(const fs::path& dir) {
  std::vector<std::string> f;
  if (!fs::exists(dir)) return f;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name != "summary.json" && name != "scenario.resolved.toml")
      f.push_back(name);
  }
  return f;
}

// A wing small and short enough for a unit test: h = b/16, a wake of 0.3 spans.
const char* kSmall = "[resolution]\nn_per_span = 16\ncoarse_n_per_span = 8\n[run]\nspans = 0.3\n";

}  // namespace

TEST(EllipticWingLabel, GivesTheAspectRatioExactly) {
  EXPECT_EQ(validation::elliptic_wing_label(8.0, 96), "AR8_n96");
  EXPECT_EQ(validation::elliptic_wing_label(6.5, 48), "AR6.5_n48");
  EXPECT_EQ(validation::elliptic_wing_label(6.25, 48), "AR6.25_n48");
  EXPECT_NE(validation::elliptic_wing_label(6.5, 48), validation::elliptic_wing_label(7.0, 48));
}

TEST(EllipticWingCli, EqualAspectRatiosAreBadInputAndNothingRuns) {
  const fs::path d = tmp("equal_ar");
  const auto f =
      write_file(d / "s.toml", std::string("kind = \"elliptic-wing\"\n") + kSmall +
                                   "[wing]\naspect_ratio = 7\nsecond_aspect_ratio = 7\n");
  const Cli r = cli({"run", f, "-o", (d / "out").string(), "--no-plots", "-q", "--threads", "1"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(f + ":9"));  // file:line of the second aspect ratio
  EXPECT_THAT(r.err, HasSubstr("wing.second_aspect_ratio"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("internal error")));
  EXPECT_THAT(run_files(d / "out"), ::testing::IsEmpty());
}

TEST(EllipticWingCli, CoarseResolutionNotBelowTheFineIsBadInput) {
  const fs::path d = tmp("coarse");
  const auto f = write_file(d / "s.toml", std::string("kind = \"elliptic-wing\"\n") + kSmall);
  const Cli r = cli({"run", f, "-o", (d / "out").string(), "--no-plots", "-q", "--threads", "1",
                     "--set", "resolution.coarse_n_per_span=16"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--set resolution.coarse_n_per_span=16"));
  EXPECT_THAT(r.err, HasSubstr("must be below resolution.n_per_span"));
  EXPECT_THAT(run_files(d / "out"), ::testing::IsEmpty());
}

TEST(EllipticWingCli, FractionalAspectRatioLabelsItsRuns) {
  const fs::path d = tmp("fractional");
  const auto f =
      write_file(d / "s.toml", std::string("kind = \"elliptic-wing\"\n") + kSmall +
                                   "[wing]\naspect_ratio = 6.5\nsecond_aspect_ratio = 7\n");
  // The tolerances need not be met at this resolution: a completed run exits 0 whatever its
  // verdict (`flapsim validate` is the command that fails on it).
  const Cli r = cli({"run", f, "-o", (d / "out").string(), "--no-plots", "-q", "--threads", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* run : {"AR6.5_n8", "AR6.5_n16", "AR7_n8", "AR7_n16"})
    EXPECT_TRUE(fs::exists(d / "out" / (std::string(run) + ".csv"))) << run;
  std::ifstream s(d / "out" / "summary.json");
  const auto j = nlohmann::json::parse(s);
  EXPECT_TRUE(j["validation"]["metrics"].contains("AR6.5_n16"));
}

TEST(WingRun, PrescribedWakeClosesAndRemappedStationsSpanTheWing) {
  const fs::path d = tmp("run");
  io::Output out(d.string());
  io::Progress progress(false);
  validation::WingSpec w;
  w.name = "w";
  w.n_per_span = 16;
  w.spans = 0.5;
  const validation::WingOutcome o = validation::run_wing(w, out, progress);
  EXPECT_TRUE(o.converged);
  EXPECT_GT(o.closure_scale, 0);
  EXPECT_TRUE(validation::vorticity_closes(o));  // bound + shed integrate to zero
  EXPECT_EQ(o.t.size(), static_cast<std::size_t>(o.steps));
  EXPECT_GT(o.cl, 0);
  EXPECT_LT(o.cl, o.cl_prandtl * 1.5);
  for (long i = 0; i < 20; ++i) {
    const std::vector<double> y = validation::remapped_stations(1.0, 8, i);
    ASSERT_GE(y.size(), 5u);
    ASSERT_LE(y.size(), 13u);
    EXPECT_DOUBLE_EQ(y.front(), -0.5);
    EXPECT_DOUBLE_EQ(y.back(), 0.5);
    for (std::size_t k = 1; k < y.size(); ++k) EXPECT_LT(y[k - 1], y[k]);
  }
}
