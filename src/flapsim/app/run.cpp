// Running one scenario into its output folder, with the error convention of cli.hpp.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <spdlog/spdlog.h>

#include "flapsim/app/cli.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/checkpoint.hpp"
#include "flapsim/io/interrupt.hpp"
#include "flapsim/io/output.hpp"

namespace fs = std::filesystem;

namespace flapsim::app {

namespace {

std::string iso_now() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

/// Runs the plot scripts; returns the list of problems (empty when all went well).
std::vector<std::string> run_plots(const scenario::Kind& kind, const std::string& out_dir) {
  std::vector<std::string> problems;
  const std::string python = "/usr/bin/python3";  // Debian's, which has python3-matplotlib
  if (!fs::exists(python)) return {"no /usr/bin/python3: plots not drawn"};
  std::vector<std::string> scripts{"plot.py"};
  scripts.insert(scripts.end(), kind.plot_scripts.begin(), kind.plot_scripts.end());
  for (const auto& s : scripts) {
    const std::string script = (fs::path(home_dir()) / "tools" / s).string();
    if (!fs::exists(script)) {
      problems.push_back("plot script not found: " + script);
      continue;
    }
    const std::string cmd = python + " " + shell_quote(script) + " " + shell_quote(out_dir) +
                            " > " + shell_quote(out_dir + "/plots.log") + " 2>&1";
    if (std::system(cmd.c_str()) != 0)
      problems.push_back(s + " failed (see " + out_dir + "/plots.log)");
  }
  return problems;
}

}  // namespace

std::uint64_t resolved_hash(const std::string& resolved) {
  std::string keys;
  std::size_t a = 0;
  while (a < resolved.size()) {
    std::size_t b = resolved.find('\n', a);
    if (b == std::string::npos) b = resolved.size();
    if (resolved[a] != '#') keys.append(resolved, a, b - a).push_back('\n');
    a = b + 1;
  }
  return io::scenario_hash(keys);
}

void check_resumable(const scenario::Kind& kind, const std::string& resolved,
                     const std::string& program, const std::string& out_dir) {
  if (!kind.resumable)
    throw InputError(out_dir + "/scenario.resolved.toml",
                     "kind '" + kind.name + "' writes no checkpoints: --resume continues only " +
                         "the kinds that do (flapsim describe KIND: output.checkpoint_every)");
  // OUT/checkpoint.bin, or the checkpoints of a kind of several runs (checkpoint_NAME.bin).
  std::vector<std::string> paths;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("checkpoint", 0) == 0 && e.path().extension() == ".bin")
      paths.push_back(e.path().string());
  }
  if (paths.empty())
    throw InputError((fs::path(out_dir) / "checkpoint.bin").string(),
                     "no checkpoint: the run stopped before its first one "
                     "(output.checkpoint_every periods); run it again without --resume");
  for (const std::string& path : paths) {
    const io::CheckpointReader r = io::CheckpointReader::open(path);
    if (r.program() != program)
      throw InputError(path, "written by " + r.program() + ", this is " + program +
                                 ": a run resumes only with the flapsim that started it");
    if (r.scenario_hash() != resolved_hash(resolved))
      throw InputError(path, "written for another scenario than " + out_dir +
                                 "/scenario.resolved.toml as this flapsim reads it (the file "
                                 "was changed, or this flapsim has other keys or defaults): a "
                                 "run resumes only with its own");
  }
}

RunReport run_scenario(const scenario::Scenario& sc, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const scenario::Kind& kind = *sc.kind;
  RunReport rep;
  const int threads = resolve_threads(opt.threads);
  omp_set_num_threads(threads);
  const std::string resolved = scenario::resolved_toml(kind, sc.params);
  const std::string program = "flapsim " FLAPSIM_VERSION;
  if (opt.resume) check_resumable(kind, resolved, program, opt.out_dir);

  io::Output out(opt.out_dir);
  out.set_identity(program, resolved_hash(resolved));
  out.set_resuming(opt.resume);
  if (!opt.resume) {  // a resumed run keeps the folder's (the same text, checked above)
    // A new run replaces the folder's: an earlier run's checkpoints are not its own.
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out.dir(), ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("checkpoint", 0) == 0 && e.path().extension() == ".bin") fs::remove(e.path());
    }
    std::ofstream f(out.path("scenario.resolved.toml"));
    f << resolved;
    if (!f) throw RunError(-1, "I/O", "cannot write " + out.path("scenario.resolved.toml"));
  }
  auto& s = out.summary();
  s["program"] = "flapsim " FLAPSIM_VERSION;
  s["build_type"] = FLAPSIM_BUILD_TYPE;
  s["kind"] = kind.name;
  s["title"] = sc.params.string("title");
  s["scenario_file"] = sc.params.file();
  s["resolved_scenario"] = "scenario.resolved.toml";
  s["threads"] = threads;
  s["omp_wait_policy"] = std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "";
  s["started_utc"] = iso_now();
  s["status"] = "running";  // a folder whose summary still says this is not a finished result
  out.write_summary();

  io::Progress progress(!opt.quiet);
  scenario::RunContext ctx{out, progress, threads, opt.quick, {}};
  try {
    kind.run(sc.params, ctx);
    rep.status = "ok";
  } catch (const io::Interrupted& e) {  // SIGINT/SIGTERM, between two steps (io/interrupt.hpp)
    rep.status = "interrupted", rep.reason = e.what(), rep.exit_code = 128 + e.signal();
    s["interrupted"] = {{"signal", e.signal()}, {"step", e.step()}, {"t_s", e.t()}};
  } catch (const InputError& e) {
    rep.status = "failed", rep.reason = e.what(), rep.exit_code = 2;
  } catch (const RunError& e) {
    rep.status = "failed", rep.reason = e.what(), rep.exit_code = 1;
    // A solver that does not know the time loop (lines, multibody) reports no step: name the
    // one being computed, the step after the last one the kind's loop reported.
    if (e.step() < 0 && progress.started()) {
      char at[96];
      std::snprintf(at, sizeof at,
                    "step %ld (after t = %.6g s): ", std::max(progress.last_step(), 0L) + 1,
                    progress.last_t());
      rep.reason = (progress.label().empty() ? "" : progress.label() + " ") + at + rep.reason;
    }
  } catch (const std::exception& e) {
    rep.status = "failed", rep.reason = std::string("internal error: ") + e.what();
    rep.exit_code = 1;
  }
  progress.finish();
  rep.result = ctx.result;
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  s["status"] = rep.status;
  if (!rep.reason.empty()) s["reason"] = rep.reason;
  s["wall_s"] = rep.wall_s;
  if (rep.status == "ok") {
    s["results"] = ctx.result.headline;
    if (kind.validation) {
      s["validation"] = {{"passed", ctx.result.passed},
                         {"metrics", ctx.result.metrics},
                         {"reference", ctx.result.reference}};
      for (const auto& c : ctx.result.checks)
        s["validation"]["checks"].push_back(
            {{"name", c.name}, {"passed", c.passed}, {"detail", c.detail}});
    } else if (!ctx.result.metrics.empty())
      s["metrics"] = ctx.result.metrics;
  }
  out.write_summary();

  if (rep.status == "ok" && opt.plots) {
    auto problems = run_plots(kind, out.dir());
    s["plots"] = problems.empty() ? nlohmann::json("plots/") : nlohmann::json(problems);
    for (const auto& p : problems) spdlog::warn("{}", p);
    out.write_summary();
  }
  return rep;
}

}  // namespace flapsim::app
