// Scenario kinds: what `flapsim run FILE.toml` and `flapsim validate CASE` can run.
//
// A kind has a name (the file's top-level `kind = "..."`), a schema for its keys, and a run
// function. Each file in src/flapsim/cases/ registers its kinds at static-initialisation time:
//
//   FLAPSIM_REGISTER_KIND(vortex_ring, [] {
//     scenario::Kind k;
//     k.name = "vortex-ring";
//     k.summary = "Thin-core vortex ring: translation speed vs Saffman";
//     k.validation = true;                       // listed by `flapsim validate`
//     k.schema.real("ring.radius", 1.0, Schema::positive(), "m", "ring radius R");
//     k.run = [](const scenario::Params& p, scenario::RunContext& ctx) { ... };
//     return k;
//   }());
//
// The run function reads its parameters from Params (already validated against the schema),
// writes outputs through ctx.out (io/output.hpp), reports progress through ctx.progress, and
// fills ctx.result (result.hpp): the headline results, the console table rows, and for
// validation cases the verdict with its checks, metrics and reference. It throws InputError for
// cross-key problems found while building models and RunError for failures during the run.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/scenario/result.hpp"
#include "flapsim/scenario/schema.hpp"

namespace flapsim::io {
class Output;
class Progress;
}  // namespace flapsim::io

namespace flapsim::scenario {

/// What a run function gets besides its parameters.
struct RunContext {
  io::Output& out;         ///< output folder: summary, time series, VTK fields, plots
  io::Progress& progress;  ///< progress line on stderr (silent when not a terminal / --quiet)
  int threads = 1;         ///< OpenMP threads the run may use (already set globally)
  bool quick = false;      ///< `flapsim validate --quick`: smallest resolutions only
  Result result;           ///< filled by the run function
};

struct Kind {
  std::string name;         ///< value of the top-level `kind` key, e.g. "vortex-ring"
  std::string summary;      ///< one line, shown by `flapsim validate --list` and `run --help`
  bool validation = false;  ///< a validation case: `flapsim validate NAME` runs it on defaults
  Schema schema;            ///< the kind's keys (the common keys are added by the registry)
  std::function<void(const Params&, RunContext&)> run;
  /// Optional: scripts in tools/ run as `/usr/bin/python3 tools/SCRIPT OUTDIR` after the run
  /// (tools/plot.py, the generic time-series plots, always runs).
  std::vector<std::string> plot_scripts;
  /// Optional: `flapsim export-mjcf FILE.toml` for kinds that hold a multibody model; returns
  /// the MJCF XML text.
  std::function<std::string(const Params&)> export_mjcf;
  /// Optional: the size of the run without running it, as printed by `flapsim check` (for a
  /// flow run: "grid" [n0, n1, n2], "nodes", "h_m", "dt_s", "steps", "memory_estimate_B",
  /// "memory_checkpoint_B" (its part for checkpoints, if on), "memory_available_B"). Throws
  /// InputError like the run would for input it cannot run.
  std::function<nlohmann::json(const Params&)> plan;
  /// The kind writes checkpoints (key output.checkpoint_every) that `flapsim run --resume OUT`
  /// continues from; other kinds refuse --resume.
  bool resumable = false;
};

/// Registers a kind; returns true (for use in a static initialiser). Duplicate names abort.
bool register_kind(Kind kind);
/// All registered kinds, sorted by name.
std::vector<const Kind*> kinds();
/// The kind with that name, or nullptr.
const Kind* find_kind(const std::string& name);

}  // namespace flapsim::scenario

#define FLAPSIM_REGISTER_KIND(ident, expr) \
  static const bool flapsim_kind_registered_##ident = ::flapsim::scenario::register_kind(expr)
