// What a run reports back: the validation verdict with its checks, the numbers behind it, and
// the result table printed on the console at the end of `flapsim run` and `flapsim validate`.
//
// A kind fills ctx.result (kind.hpp). The console shows a short table (3-4 significant digits
// with units, app/result_table.hpp); summary.json keeps every number at full precision:
//
//   R.add_row("lift, period mean", -FZ, "N", "weight " + ...);   // rows in the order added
//   R.add_row("steps per period", std::to_string(spp));           // a count, a name, a state
//   R.check("periodicity", periods >= 5, "needs >= 5 periods");   // ANDed into R.passed
//
// A kind that adds no rows gets them derived from `headline` (app::rows_from_headline).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace flapsim::scenario {

/// One line of the console result table: "label   value unit   note".
struct ResultRow {
  std::string label;  ///< what the number is, e.g. "lift, period mean"
  double value = 0;   ///< in `unit`; shown with 4 significant digits
  std::string unit;   ///< e.g. "N", "N m", "m^2"; empty for a dimensionless number
  std::string note;   ///< context shown after the unit, e.g. "weight 11.77 N"
  std::string text;   ///< when not empty, shown instead of `value` (a count, a name, a state)
};

/// One acceptance criterion of a validation case; the failed ones are named in the verdict,
/// e.g. "validation: FAIL (periodicity: needs >= 5 periods)".
struct Check {
  std::string name;  ///< short name, e.g. "periodicity"
  bool passed = true;
  std::string detail;  ///< what the criterion asks or what was measured, e.g. "0.031 > 0.01"
};

/// Outcome of a run: for validation cases, whether it passed and the numbers behind it.
struct Result {
  bool passed = true;  ///< validation verdict (true for plain simulations that finish)
  nlohmann::json metrics = nlohmann::json::object();    ///< measured numbers
  nlohmann::json reference = nlohmann::json::object();  ///< what they are compared with
  /// Results written to summary.json "results" (full precision); also the source of the
  /// console table when `table` is empty.
  nlohmann::json headline = nlohmann::json::object();
  /// The console result table, in the order added; empty: derived from `headline`.
  std::vector<ResultRow> table;
  /// The acceptance checks a validation case reports (optional; `passed` is the verdict).
  std::vector<Check> checks;

  /// Appends a number with its unit to the console table.
  void add_row(std::string label, double value, std::string unit = "", std::string note = "") {
    table.push_back({std::move(label), value, std::move(unit), std::move(note), {}});
  }
  /// Appends a row whose value is text (a count, a name, a state).
  void add_row(std::string label, std::string text, std::string note = "") {
    table.push_back({std::move(label), 0.0, {}, std::move(note), std::move(text)});
  }
  /// Records an acceptance check and folds it into `passed`; returns ok.
  bool check(std::string name, bool ok, std::string detail = "") {
    checks.push_back({std::move(name), ok, std::move(detail)});
    passed = passed && ok;
    return ok;
  }
};

}  // namespace flapsim::scenario
