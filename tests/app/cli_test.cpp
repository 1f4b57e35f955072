// The command line end to end, in-process: exit codes and messages for bad input, the output
// folder of a run, failure reporting, validation JSON, and repeating a run from its
// scenario.resolved.toml.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "flapsim/app/cli.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/output.hpp"

using namespace flapsim;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

// A harmonic oscillator x'' = -w^2 x integrated with the symplectic (semi-implicit) Euler
// scheme: a small real computation whose output the tests can check.
void oscillator(const scenario::Params& p, scenario::RunContext& ctx) {
  const double w = p.real("osc.omega"), dt = p.real("osc.dt");
  const long n = p.integer("osc.steps");
  double x = p.real("osc.x0"), v = 0.0;
  auto& ts = ctx.out.timeseries({"t_s", "x_m", "v_m_per_s", "E_J"});
  ctx.progress.start("oscillator", n);
  const double e0 = 0.5 * w * w * x * x;
  double max_drift = 0;
  for (long i = 0; i <= n; ++i) {
    const double e = 0.5 * v * v + 0.5 * w * w * x * x;
    max_drift = std::max(max_drift, std::abs(e - e0) / e0);
    ts.row({i * dt, x, v, e});
    if (p.boolean("osc.fail") && i == 3) throw RunError(i, "x", "NaN detected (test)");
    v -= dt * w * w * x;
    x += dt * v;
    ctx.progress.update(i, i * dt);
  }
  io::PolyData pd;
  pd.points = {{0, 0, 0}, {x, 0, 0}};
  pd.lines = {{0, 1}};
  ctx.out.poly("spring", n, n * dt, pd);
  ctx.result.headline["x_final_m"] = x;
  ctx.result.metrics["energy_drift"] = max_drift;
  // Symplectic Euler: the energy error is bounded by O(w dt) relative (it does not grow).
  ctx.result.reference["energy_drift_max"] = w * dt;
  ctx.result.add_row("x at the end", x, "m");
  ctx.result.add_row("steps", std::to_string(n));
  char drift[80];
  std::snprintf(drift, sizeof drift, "%.3g > %.3g", max_drift, w * dt);
  ctx.result.check("energy drift", max_drift <= w * dt, drift);
}

scenario::Kind osc_kind(const std::string& name, bool validation) {
  scenario::Kind k;
  k.name = name;
  k.summary = "harmonic oscillator (CLI tests)";
  k.validation = validation;
  k.schema.real("osc.omega", 2.0, scenario::Schema::positive(), "rad/s", "angular frequency")
      .real("osc.dt", 0.01, scenario::Schema::positive(), "s", "time step")
      .integer("osc.steps", 200, {1, 1e7}, "number of steps")
      .real("osc.x0", 1.0, {}, "m", "initial position")
      .boolean("osc.fail", false, "throw a RunError at step 3 (tests the failure path)");
  k.run = oscillator;
  return k;
}

const bool reg1 = scenario::register_kind(osc_kind("test-oscillator", false));
const bool reg2 = scenario::register_kind(osc_kind("test-osc-validation", true));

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
  int code = app::main(static_cast<int>(argv.size()), argv.data());
  Cli r{code, testing::internal::GetCapturedStdout(), testing::internal::GetCapturedStderr()};
  return r;
}

fs::path tmp(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("flapsim_cli_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write_file(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
  return p.string();
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

nlohmann::json summary(const fs::path& dir) {
  return nlohmann::json::parse(slurp(dir / "summary.json"));
}

}  // namespace

TEST(Cli, RunWritesTheOutputFolder) {
  ASSERT_TRUE(reg1 && reg2);
  const fs::path d = tmp("run");
  const auto f = write_file(d / "s.toml", "kind = \"test-oscillator\"\n[osc]\nsteps = 50\n");
  Cli r = cli({"run", f, "--out", (d / "out").string(), "--no-plots", "--threads", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  // The result table: what was run, the rows, where the outputs are.
  EXPECT_THAT(r.out,
              HasSubstr("test-oscillator\n  scenario   " + f + "\n  threads    1, wall time"));
  EXPECT_THAT(r.out, HasSubstr("results\n  x at the end"));
  EXPECT_THAT(r.out, ::testing::ContainsRegex(" m\n  steps +50\n"));
  EXPECT_THAT(r.out, HasSubstr("outputs in " + (d / "out").string() + "/\n"));
  EXPECT_THAT(r.out, HasSubstr("timeseries.csv"));
  EXPECT_THAT(r.out, HasSubstr("fields/spring.pvd (ParaView)"));
  auto s = summary(d / "out");
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["kind"], "test-oscillator");
  EXPECT_EQ(s["threads"], 1);
  EXPECT_TRUE(s["results"].contains("x_final_m"));
  EXPECT_TRUE(fs::exists(d / "out" / "scenario.resolved.toml"));
  EXPECT_TRUE(fs::exists(d / "out" / "fields" / "spring.pvd"));
  EXPECT_THAT(slurp(d / "out" / "timeseries.csv"), HasSubstr("t_s,x_m,v_m_per_s,E_J\n"));
}

TEST(Cli, RunFromResolvedScenarioRepeatsTheRunExactly) {
  const fs::path d = tmp("repeat");
  const auto f = write_file(d / "s.toml", "kind = \"test-oscillator\"\n[osc]\nomega = 3.3\n");
  ASSERT_EQ(cli({"run", f, "-o", (d / "a").string(), "--no-plots", "--set", "osc.dt=0.0123"}).code,
            0);
  Cli r = cli({"run", (d / "a" / "scenario.resolved.toml").string(), "-o", (d / "b").string(),
               "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string a = slurp(d / "a" / "timeseries.csv"), b = slurp(d / "b" / "timeseries.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_THAT(slurp(d / "b" / "scenario.resolved.toml"), HasSubstr("dt = 0.0123"));
}

TEST(Cli, BadInputExitsTwoWithFileLineAndKey) {
  const fs::path d = tmp("bad");
  const auto unknown = write_file(d / "u.toml", "kind = \"test-oscillator\"\n[osc]\nomegaa = 3\n");
  Cli r = cli({"run", unknown, "-o", (d / "o1").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("flapsim: error: " + unknown + ":3: unknown key 'osc.omegaa'"));
  EXPECT_FALSE(fs::exists(d / "o1"));  // checked before anything is written

  const auto type =
      write_file(d / "t.toml", "kind = \"test-oscillator\"\n[osc]\nsteps = \"many\"\n");
  r = cli({"run", type, "-o", (d / "o2").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(type + ":3: key 'osc.steps' must be an integer"));

  const auto range = write_file(d / "r.toml", "kind = \"test-oscillator\"\n[osc]\ndt = 0\n");
  r = cli({"run", range, "-o", (d / "o3").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(range + ":3: key 'osc.dt' = 0 is out of range: must be > 0 s"));

  r = cli({"run", (d / "missing.toml").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing.toml: cannot open scenario file"));

  const auto ok = write_file(d / "ok.toml", "kind = \"test-oscillator\"\n");
  r = cli({"run", ok, "--set", "osc.nope=1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("flapsim: error: --set osc.nope=1: unknown key 'osc.nope'"));

  r = cli({"run", ok, "--bogus-flag"});
  EXPECT_EQ(r.code, 2);
}

TEST(Cli, FailureDuringRunExitsOneAndSummarySaysFailed) {
  const fs::path d = tmp("fail");
  const auto f = write_file(d / "f.toml", "kind = \"test-oscillator\"\n[osc]\nfail = true\n");
  Cli r = cli({"run", f, "-o", (d / "out").string(), "--no-plots"});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("step 3: x: NaN detected"));
  auto s = summary(d / "out");
  EXPECT_EQ(s["status"], "failed");
  EXPECT_THAT(s["reason"].get<std::string>(), HasSubstr("step 3"));
  EXPECT_FALSE(s.contains("results"));
}

TEST(Cli, ValidateJsonPrintsOneObjectPerCase) {
  const fs::path d = tmp("validate");
  Cli r = cli({"validate", "test-osc-validation", "--json", "-o", d.string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["case"], "test-osc-validation");
  EXPECT_EQ(j["passed"], true);
  EXPECT_LT(j["metrics"]["energy_drift"].get<double>(),
            j["reference"]["energy_drift_max"].get<double>());
  EXPECT_GE(j["wall_s"].get<double>(), 0.0);
  // A case that fails its criterion exits 1 (dt too large for the bound).
  r = cli({"validate", "test-osc-validation", "--json", "-o", d.string(), "--set", "osc.dt=1.5"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(nlohmann::json::parse(r.out)["passed"], false);
  r = cli({"validate", "no-such-case"});
  EXPECT_EQ(r.code, 2);
  r = cli({"validate", "test-osc-validation", "-o", d.string(), "--set", "osc.nope=1"});
  EXPECT_EQ(r.code, 2);
  r = cli({"validate", "--list"});
  EXPECT_THAT(r.out, HasSubstr("test-osc-validation"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("test-oscillator\t")));
}

TEST(Cli, ValidateTablePrintsOneBlockPerCaseWithTheFailedChecks) {
  const fs::path d = tmp("validate-table");
  Cli r = cli({"validate", "test-osc-validation", "-o", d.string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("PASS test-osc-validation  ("));
  EXPECT_THAT(r.out, HasSubstr("    x at the end"));
  EXPECT_THAT(r.out, HasSubstr("1 passed, 0 failed; outputs in " + d.string() + "/CASE/"));
  r = cli({"validate", "test-osc-validation", "-o", d.string(), "-q", "--set", "osc.dt=1.5"});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("FAIL test-osc-validation  ("));
  EXPECT_THAT(r.out, HasSubstr("  failed: energy drift: "));
  EXPECT_THAT(r.out, HasSubstr("0 passed, 1 failed"));
  auto s = summary(d / "test-osc-validation");
  EXPECT_EQ(s["validation"]["passed"], false);
  EXPECT_EQ(s["validation"]["checks"][0]["name"], "energy drift");
}

TEST(Cli, RunOfAValidationKindThatFailsItsCheckCompletesWithExitZero) {
  // `run` reports the verdict; only `validate` fails on it.
  const fs::path d = tmp("run-verdict");
  const auto f = write_file(d / "v.toml", "kind = \"test-osc-validation\"\n[osc]\ndt = 1.5\n");
  Cli r = cli({"run", f, "-o", (d / "out").string(), "--no-plots", "-q"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("validation: FAIL (energy drift: "));
  EXPECT_EQ(summary(d / "out")["status"], "ok");
  EXPECT_EQ(summary(d / "out")["validation"]["passed"], false);
  r = cli({"run", f, "-o", (d / "out2").string(), "--no-plots", "-q", "--set", "osc.dt=0.01"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("validation: PASS\n"));
}

TEST(Cli, HelpShowsExamples) {
  Cli r = cli({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("Examples:"));
  r = cli({"run", "--help"});
  EXPECT_THAT(r.out, HasSubstr("flapsim run scenarios/default.toml"));
  EXPECT_THAT(r.out, HasSubstr("Exit codes:\n  0  the run completed"));
  EXPECT_THAT(r.out, HasSubstr("1  the run failed"));
  EXPECT_THAT(r.out, HasSubstr("2  bad input"));
  r = cli({"validate", "--help"});
  EXPECT_THAT(r.out, HasSubstr("flapsim validate --all --json"));
  EXPECT_THAT(r.out, HasSubstr("Exit codes:\n  0  every case passed\n  1  a case failed"));
  EXPECT_THAT(r.out, HasSubstr("2  bad input"));
}

TEST(Cli, InfoNamesLibraries) {
  Cli r = cli({"info"});
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("FFTW"));
  EXPECT_THAT(r.out, HasSubstr("Eigen"));
  EXPECT_THAT(r.out, HasSubstr("MPI"));
}
