// The console result table: 4 significant digits, units from headline key suffixes, column
// alignment, the verdict with its failed checks, and the listing of the outputs that exist.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "flapsim/app/result_table.hpp"

using namespace flapsim;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

TEST(CliTable, FormatsFourSignificantDigitsAndIntegersExactly) {
  EXPECT_EQ(app::format_value(11.77123456789), "11.77");
  EXPECT_EQ(app::format_value(-0.30712345), "-0.3071");
  EXPECT_EQ(app::format_value(1.2345678e-5), "1.235e-05");
  EXPECT_EQ(app::format_value(4.0), "4");
  EXPECT_EQ(app::format_value(262144.0), "262144");
  EXPECT_EQ(app::format_value(12345.678), "12346");
  EXPECT_EQ(app::format_value(3.0e9), "3e+09");
  EXPECT_EQ(app::format_value(-0.0), "0");
  EXPECT_EQ(app::format_value(std::nan("")), "nan");
  EXPECT_EQ(app::format_value(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(CliTable, UnitSuffixesOfHeadlineKeys) {
  using P = std::pair<std::string, std::string>;
  EXPECT_EQ(app::split_unit("FX_mean_N"), P("FX_mean", "N"));
  EXPECT_EQ(app::split_unit("MY_cog_mean_Nm"), P("MY_cog_mean", "N m"));
  EXPECT_EQ(app::split_unit("P_mean_W"), P("P_mean", "W"));
  EXPECT_EQ(app::split_unit("S_both_wings_m2"), P("S_both_wings", "m^2"));
  EXPECT_EQ(app::split_unit("cbar_m"), P("cbar", "m"));
  EXPECT_EQ(app::split_unit("pendulum_period_s"), P("pendulum_period", "s"));
  EXPECT_EQ(app::split_unit("precession_rate_rad_s"), P("precession_rate", "rad/s"));
  EXPECT_EQ(app::split_unit("speed_m_per_s"), P("speed", "m/s"));
  EXPECT_EQ(app::split_unit("stroke_deg"), P("stroke", "deg"));
  EXPECT_EQ(app::split_unit("f_Hz"), P("f", "Hz"));
  EXPECT_EQ(app::split_unit("mass_kg"), P("mass", "kg"));
  EXPECT_EQ(app::split_unit("energy_J"), P("energy", "J"));
  EXPECT_EQ(app::split_unit("max_torque_error_rel"), P("max_torque_error", "relative"));
  // No suffix: the key as it is (a coefficient, a count, a key that only looks like one).
  EXPECT_EQ(app::split_unit("CZ"), P("CZ", ""));
  EXPECT_EQ(app::split_unit("steps_per_period"), P("steps_per_period", ""));
  EXPECT_EQ(app::split_unit("grid_nodes"), P("grid_nodes", ""));
  EXPECT_EQ(app::split_unit("_N"), P("_N", ""));
}

TEST(CliTable, RowsFromHeadlineSkipNestedObjects) {
  const nlohmann::json h = {
      {"lift_mean_N", 11.7712345}, {"CZ", -0.51234567},    {"status", "ok"},
      {"converged", true},         {"grid_nodes", 262144}, {"polar", {{"source", "table"}}},
      {"periods", {1, 2}}};
  const auto rows = app::rows_from_headline(h);
  std::vector<std::string> labels;
  for (const auto& r : rows) labels.push_back(r.label);
  EXPECT_THAT(labels, ElementsAre("CZ", "converged", "grid_nodes", "lift_mean", "status"));
  EXPECT_EQ(rows[3].unit, "N");
  EXPECT_DOUBLE_EQ(rows[3].value, 11.7712345);
  EXPECT_EQ(rows[1].text, "true");
  EXPECT_EQ(rows[4].text, "ok");
  EXPECT_THAT(app::nested_keys(h), ElementsAre("periods", "polar"));

  const std::string t = app::format_rows(rows, "  ");
  EXPECT_EQ(t,
            "  CZ          -0.5123\n"
            "  converged      true\n"
            "  grid_nodes   262144\n"
            "  lift_mean     11.77 N\n"
            "  status           ok\n");
}

TEST(CliTable, ExplicitRowsKeepTheirOrderUnitsAndNotes) {
  scenario::Result r;
  r.headline = {{"ignored_N", 1.0}};
  r.add_row("lift, period mean", 11.8123, "N", "weight 11.77 N");
  r.add_row("pitching moment", -0.0123456, "N m");
  r.add_row("C_Z", 0.51234);
  r.add_row("polar", "xfoil tables, Re 2e4 .. 2e5");
  const auto rows = app::result_rows(r);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(app::format_rows(rows, ""),
            "lift, period mean     11.81 N    weight 11.77 N\n"
            "pitching moment    -0.01235 N m\n"
            "C_Z                  0.5123\n"
            "polar              xfoil tables, Re 2e4 .. 2e5\n");
}

TEST(CliTable, VerdictNamesTheFailedChecks) {
  scenario::Result r;
  EXPECT_EQ(app::verdict(r), "PASS");
  EXPECT_TRUE(r.check("lift peak phase", true, "|0.02| < 0.1"));
  EXPECT_EQ(app::verdict(r), "PASS");
  EXPECT_FALSE(r.check("periodicity", false, "needs >= 5 periods"));
  r.check("thrust in the downstroke", false);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(app::verdict(r), "FAIL (periodicity: needs >= 5 periods; thrust in the downstroke)");
  scenario::Result bare;
  bare.passed = false;  // a kind that reports no checks
  EXPECT_EQ(app::verdict(bare), "FAIL");
}

TEST(CliTable, RunTableShowsWhatWasRunResultsVerdictAndExistingOutputs) {
  const fs::path d = fs::temp_directory_path() / "flapsim_result_table_test";
  fs::remove_all(d);
  fs::create_directories(d / "fields");
  fs::create_directories(d / "plots");
  for (const char* f : {"summary.json", "scenario.resolved.toml", "timeseries.csv", "plots.log",
                        "fields/wing.pvd", "fields/wing_000010.vtp", "plots/forces.png"})
    std::ofstream(d / f) << "x";

  scenario::Result r;
  r.headline = {{"P_mean_W", 2.345678}, {"times", {{"wall_s", 3.0}}}};
  r.check("periodicity", false, "needs >= 5 periods");
  const std::string t = app::run_table(
      {"ibis-fixed", "scenarios/default.toml", "default", 2, 12.345, d.string(), true}, r);
  EXPECT_THAT(t, HasSubstr("ibis-fixed \"default\"\n"));
  EXPECT_THAT(t, HasSubstr("  scenario   scenarios/default.toml\n"));
  EXPECT_THAT(t, HasSubstr("  threads    2, wall time 12.3 s\n"));
  EXPECT_THAT(t, HasSubstr("results\n  P_mean  2.346 W\n"));
  EXPECT_THAT(t, HasSubstr("(in summary.json only: times)"));
  EXPECT_THAT(t, HasSubstr("validation: FAIL (periodicity: needs >= 5 periods)\n"));
  EXPECT_THAT(t, HasSubstr("outputs in " + d.string() + "/\n"));
  EXPECT_THAT(t, HasSubstr("  summary.json (every result, full precision), "
                           "scenario.resolved.toml, timeseries.csv\n"));
  EXPECT_THAT(t, HasSubstr("  fields/wing.pvd (ParaView)\n"));
  EXPECT_THAT(t, HasSubstr("  plots/forces.png\n"));
  EXPECT_THAT(t, Not(HasSubstr("plots.log")));
  EXPECT_THAT(t, Not(HasSubstr(".vtp")));

  // A plain simulation shows no verdict; the validate block is the short form.
  scenario::Result plain;
  plain.headline = {{"x_final_m", 0.5}};
  EXPECT_THAT(app::run_table({"osc", "o.toml", "", 1, 0.5, d.string(), false}, plain),
              Not(HasSubstr("validation")));
  plain.passed = false;  // a validation kind that reports no checks points to summary.json
  EXPECT_THAT(app::run_table({"osc", "o.toml", "", 1, 0.5, d.string(), true}, plain),
              HasSubstr("validation: FAIL (criteria and measured values: summary.json"));
  const std::string b =
      app::validate_block({"ibis-fixed", "", "", 2, 12.345, d.string(), true}, r, false, "");
  EXPECT_EQ(b,
            "FAIL ibis-fixed  (12.3 s)\n"
            "    P_mean  2.346 W\n"
            "  failed: periodicity: needs >= 5 periods\n");
  fs::remove_all(d);
}
