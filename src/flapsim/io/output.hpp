// The output folder of a run (DESIGN.md "Outputs"):
//   DIR/summary.json            what was run and the headline results ("status": ok|failed)
//   DIR/scenario.resolved.toml  every key with its value: `flapsim run` it to repeat the run
//   DIR/timeseries.csv          one row per step, columns named with units
//   DIR/fields/NAME_000123.vti|.vtp and DIR/fields/NAME.pvd   VTK over time, for ParaView
//   DIR/plots/*.png             drawn from the CSV by tools/plot.py
// Scenario kinds write through this class only, so every run's folder looks the same.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/io/csv.hpp"
#include "flapsim/io/vtk.hpp"

namespace flapsim::io {

class CheckpointWriter;
class CheckpointReader;

class Output {
 public:
  /// Creates dir (and dir/fields). Throws RunError if it cannot.
  explicit Output(std::string dir);

  const std::string& dir() const { return dir_; }
  /// Summary JSON, written by the app at the end (and on failure with "status": "failed").
  nlohmann::json& summary() { return summary_; }
  void write_summary() const;

  /// Opens DIR/timeseries.csv (name "timeseries") or DIR/<name>.csv with the given columns.
  CsvWriter& timeseries(std::vector<std::string> columns, const std::string& name = "timeseries");
  /// Writes DIR/fields/<name>_<step:06>.vti and indexes it in DIR/fields/<name>.pvd at time t.
  void field(const std::string& name, long step, double t, const ImageData& img,
             Precision prec = Precision::Float32);
  /// Same for poly data (.vtp): lifting lines, skeleton, feathers, particles.
  void poly(const std::string& name, long step, double t, const PolyData& poly);
  /// Absolute path of a file inside the output folder.
  std::string path(const std::string& relative) const;

  // ---- checkpoint and resume (checkpoint.hpp; coupling::CoupledRun writes and reads them) ---
  /// Who runs into this folder: the program ("flapsim X.Y.Z") and the hash of the resolved
  /// scenario (scenario_hash), recorded in every checkpoint and checked on resume.
  void set_identity(std::string program, std::uint64_t scenario_hash) {
    program_ = std::move(program);
    hash_ = scenario_hash;
  }
  const std::string& program() const { return program_; }
  std::uint64_t scenario_hash() const { return hash_; }
  /// The run continues an earlier one in this folder from its checkpoint (flapsim run --resume).
  void set_resuming(bool r) { resuming_ = r; }
  bool resuming() const { return resuming_; }
  /// The open outputs, for a checkpoint: each time series' rows and bytes, each collection's
  /// entries (blocks under "output/").
  void save(CheckpointWriter& w) const;
  /// Call before the run opens its outputs: the time series the checkpoint names continue
  /// from its rows (the file truncated back to them, then appended), the collections from its
  /// entries. Throws InputError for a damaged checkpoint or time series.
  void restore(const CheckpointReader& r);

 private:
  std::string dir_;
  std::string program_;
  std::uint64_t hash_ = 0;
  bool resuming_ = false;
  std::map<std::string, std::pair<std::size_t, std::size_t>> continue_csv_;  // rows, bytes
  nlohmann::json summary_ = nlohmann::json::object();
  std::map<std::string, std::unique_ptr<CsvWriter>> csv_;
  std::map<std::string, std::unique_ptr<Collection>> pvd_;
};

/// Progress line on stderr: "step 120/4000  t=0.30 s  85 steps/s  ETA 45 s". Silent when
/// stderr is not a terminal or when quiet. Updates at most ~4 times a second.
class Progress {
 public:
  Progress(bool enabled);
  /// Starts a phase with a known number of steps (0 = unknown).
  void start(const std::string& label, long total_steps);
  /// Step `step` (completed) at time t_s. Throws Interrupted (interrupt.hpp) after a SIGINT or
  /// SIGTERM, whether the line is shown or not: the kinds' loops stop here.
  void update(long step, double t_s);
  /// Ends the line.
  void finish();
  bool enabled() const { return enabled_; }
  /// The current phase's label, its last step reported by update (-1: none yet) and its time (s).
  const std::string& label() const { return label_; }
  long last_step() const { return last_step_; }
  bool started() const { return started_; }
  double last_t() const { return last_t_; }

 private:
  bool enabled_;
  std::string label_;
  long total_ = 0;
  long last_step_ = -1;
  bool started_ = false;
  double last_t_ = 0;
  double t0_ = 0, last_ = -1;
  bool open_ = false;
};

}  // namespace flapsim::io
