// The flapsim command line: run, validate, describe, info, export-mjcf.
//
// Exit codes: 0 success (`run`: the run completed, its validation verdict is printed whether
// PASS or FAIL; `validate`: every case passed), 1 a run failed (NaN, blow-up, I/O) or
// (`validate`) a case failed its checks, 2 bad input ("flapsim: error: <file>:<line>: <what>").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "flapsim/scenario/parse.hpp"

namespace flapsim::app {

/// Entry point (also called in-process by the tests).
int main(int argc, char** argv);

struct RunOptions {
  std::string out_dir = "out";
  int threads = 0;  ///< 0 = all cores
  bool quiet = false;
  bool plots = true;   ///< run tools/plot.py (and the kind's plot scripts) afterwards
  bool quick = false;  ///< validate --quick
  /// run --resume: out_dir holds an earlier run (its scenario.resolved.toml and checkpoint.bin)
  /// to continue from its last checkpoint.
  bool resume = false;
};

struct RunReport {
  int exit_code = 0;  ///< 0 ok, 1 failed, 2 bad input found while building models
  double wall_s = 0;
  scenario::Result result;
  std::string status;  ///< "ok" or "failed"
  std::string reason;  ///< why it failed
};

/// The hash of a resolved scenario's keys and values (io::scenario_hash of its text without
/// the comment lines, which name the file it came from): what a checkpoint records.
std::uint64_t resolved_hash(const std::string& resolved);

/// The checks of `run --resume` before anything is run (InputError if one fails): the kind
/// writes checkpoints, OUT holds one (checkpoint.bin, or checkpoint_NAME.bin for a kind of
/// several runs), and each is sound and was written by this program for this resolved scenario
/// text.
void check_resumable(const scenario::Kind& kind, const std::string& resolved,
                     const std::string& program, const std::string& out_dir);

/// Runs a parsed scenario into opt.out_dir: writes scenario.resolved.toml, summary.json
/// ("status": "running" at start, "ok" or "failed" at the end), and whatever the kind writes.
RunReport run_scenario(const scenario::Scenario& sc, const RunOptions& opt);

/// Text of `flapsim info`.
std::string info_text(int threads);
/// Number of threads to use: n > 0 as given, else all cores.
int resolve_threads(int n);
/// Folder holding tools/ and scenarios/ (the source tree, or $FLAPSIM_HOME).
std::string home_dir();

}  // namespace flapsim::app
