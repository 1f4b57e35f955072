// The short result table printed at the end of `flapsim run` (and, one block per case, of
// `flapsim validate`): what was run, the results with 4 significant digits and units, the
// validation verdict, and where the outputs are. summary.json keeps the full precision.
//
//   ibis-gait "ibis_gait"
//     scenario   scenarios/ibis_gait.toml
//     threads    2, wall time 0.32 s
//   results
//     joint power, last period      24.9 W    mean (eq. 7), both wings
//     dissipated by the feathers    24.9 W    equals the joint power for a periodic motion
//     max |tau_sY|                0.2616 N m  right wing, last period
//     coordinates                     42
//   validation: FAIL (periodicity: needs >= 5 periods)       (kinds with a verdict)
//   outputs in out/
//     summary.json (every result, full precision), scenario.resolved.toml, timeseries.csv
//     fields/feathers.pvd, fields/skeleton.pvd (ParaView)
//     plots/bird_snapshots.png, plots/bird_torques_power.png
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/scenario/result.hpp"

namespace flapsim::app {

/// A number for the console: integers as they are (up to 10^7), others with 4 significant
/// digits ("%.4g"), "nan" / "inf" spelled out.
std::string format_value(double v);

/// Splits a headline key at its unit suffix: "FX_mean_N" -> {"FX_mean", "N"},
/// "MY_cog_mean_Nm" -> {"MY_cog_mean", "N m"}, "S_m2" -> {"S", "m^2"}; {key, ""} without one.
std::pair<std::string, std::string> split_unit(const std::string& key);

/// Table rows derived from a headline object (in its key order): numbers with the unit their
/// key's suffix names, strings and booleans as text; nested objects and arrays are skipped.
std::vector<scenario::ResultRow> rows_from_headline(const nlohmann::json& headline);
/// The headline keys rows_from_headline skips (objects and arrays: only in summary.json).
std::vector<std::string> nested_keys(const nlohmann::json& headline);

/// The rows to show: result.table, or rows_from_headline(result.headline) when it is empty.
std::vector<scenario::ResultRow> result_rows(const scenario::Result& result);

/// Rows aligned in columns (label, value right-aligned, unit, note), each line after `indent`.
std::string format_rows(const std::vector<scenario::ResultRow>& rows, const std::string& indent);

/// "PASS", or "FAIL" followed by the failed checks: "FAIL (periodicity: needs >= 5 periods)".
std::string verdict(const scenario::Result& result);

/// What a finished run was, for the table's header.
struct RunInfo {
  std::string kind;
  std::string scenario_file;  ///< "" for a validation case run on its defaults
  std::string title;
  int threads = 1;
  double wall_s = 0;
  std::string out_dir;
  bool validation = false;  ///< a validation kind: the verdict is shown
};

/// Lines naming the outputs found in out_dir: top-level files, fields/*.pvd, plots/*.png.
std::vector<std::string> output_lines(const std::string& out_dir);

/// The table printed at the end of `flapsim run`.
std::string run_table(const RunInfo& run, const scenario::Result& result);

/// The block of one case printed by `flapsim validate`: "PASS name (wall)", the rows, the
/// failed checks. error: why the run stopped ("" if it finished).
std::string validate_block(const RunInfo& run, const scenario::Result& result, bool passed,
                           const std::string& error);

}  // namespace flapsim::app
