#include "flapsim/app/cli.hpp"

#include "flapsim/io/interrupt.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "flapsim/app/result_table.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::app {

namespace {

constexpr const char* kMainFooter = R"(
Examples:
  flapsim run scenarios/default.toml                  run the default scenario into out/
  flapsim run scenarios/ibis_fixed.toml --out runs/a --set resolution.h=0.04 -j 2
  flapsim validate --list                             list the validation cases
  flapsim validate vortex-ring --json                 run one case, print its JSON record
  flapsim describe vortex-ring > ring.toml            a commented template of a scenario kind
  flapsim info                                        versions, build type, threads

Exit codes: 0 ok (`run`: the run completed, whatever its validation verdict; `validate`: every
case passed), 1 a run failed or (`validate`) a case failed its checks, 2 bad input.
Outputs (run): OUT/summary.json, OUT/scenario.resolved.toml, OUT/timeseries.csv,
OUT/fields/*.pvd (open in ParaView), OUT/plots/*.png.)";

constexpr const char* kRunFooter = R"(
A scenario file is TOML: `kind = "..."` names what to simulate, the other keys set its
parameters (every key has a documented default: `flapsim describe KIND` lists them).
Unknown keys, wrong types and out-of-range values are errors naming the file and line.

Examples:
  flapsim run scenarios/default.toml
  flapsim run scenarios/ibis_gait.toml -o out/gait --set gait.f=5 --threads 2
  flapsim run scenarios/validation/vortex-ring.toml --out out/ring --set ring.radius=0.5
  flapsim run out/ring/scenario.resolved.toml --out out/ring-again    # repeat a run exactly
  flapsim run --resume out                    # continue a stopped run from its last checkpoint

Writes OUT/scenario.resolved.toml first, OUT/summary.json ("status": "running" until the run
ends, then "ok" or "failed" with the reason), the time series, fields and plots. At the end it
prints a short table: what was run, the results (4 significant digits, with units; every
number at full precision is in summary.json), the validation verdict of kinds that have one,
and the output files.

Exit codes:
  0  the run completed (a validation kind's verdict, PASS or FAIL, is printed, not an error:
     `flapsim validate` is the command that fails on it)
  1  the run failed (NaN, blow-up, I/O); summary.json says "status": "failed" and why
  2  bad input (file:line: problem); nothing is run
  130, 143  interrupted by SIGINT (Ctrl-C) or SIGTERM: the run stopped after its current step,
     its outputs hold every step until then, summary.json says "status": "interrupted" with the
     step and time reached; a second signal ends it at once)

Checkpoint and resume (kinds with output.checkpoint_every: ibis-fixed, ibis-trim,
ibis-speed-step, power-table): every that many periods the whole state, the flight controller's
included, goes to OUT/checkpoint.bin (power-table: checkpoint_timeseries_TAG.bin for the flight
in progress, checkpoint_power_table.bin for the flights done), replaced atomically: a kill at
any moment leaves the last one valid; SIGINT/SIGTERM also write one at the step reached. `flapsim run
--resume OUT` continues from it with the same flapsim and OUT/scenario.resolved.toml, truncates
the time series and VTK collections back to it and appends: the results are bit-identical to
a run that was not stopped (same thread count). Another version's or scenario's checkpoint, or
a damaged one, is refused (exit 2).)";

constexpr const char* kValidateFooter = R"(
Each case is a scenario kind with a reference (analytic or published) and a tolerance; it runs
on its defaults (see `flapsim describe CASE`) into OUT/CASE/. For each case it prints
PASS or FAIL with the wall time, the results (4 significant digits, with units) and the checks
that failed; summary.json in the case's folder has every number at full precision.

Examples:
  flapsim validate --list
  flapsim validate poisson-blob vortex-ring
  flapsim validate --all --json > validation.jsonl
  flapsim validate vortex-ring --set ring.core=0.1 --out out/ring-check

--json prints one line per case, and nothing else on stdout:
  {"case": NAME, "passed": bool, "metrics": {...}, "reference": {...}, "wall_s": x}

Exit codes:
  0  every case passed
  1  a case failed its checks, or its run failed
  2  bad input (unknown case, bad --set); nothing is run)";

void print_input_error(const std::exception& e) {
  std::cerr << "flapsim: error: " << e.what() << "\n";
}

int cmd_run(const std::string& file, const std::vector<std::string>& sets, RunOptions opt) {
  const scenario::Scenario sc = scenario::load_scenario(file, sets);
  spdlog::info("running '{}' (kind {}) into {}/ on {} threads", file, sc.kind->name, opt.out_dir,
               resolve_threads(opt.threads));
  RunReport rep = run_scenario(sc, opt);
  if (rep.status == "interrupted") {
    std::cerr << "flapsim: " << rep.reason << "; " << opt.out_dir
              << "/summary.json records \"status\": \"interrupted\" and the step reached\n";
    return rep.exit_code;
  }
  if (rep.status != "ok") {
    std::cerr << "flapsim: error: " << rep.reason << "\n"
              << "flapsim: the run failed; " << opt.out_dir
              << "/summary.json records \"status\": \"failed\"\n";
    return rep.exit_code;
  }
  std::cout << run_table(
      {sc.kind->name, file, sc.params.string("title"), resolve_threads(opt.threads), rep.wall_s,
       opt.out_dir, sc.kind->validation},
      rep.result);
  return 0;  // the run completed: a failed acceptance check is reported, not an error
}

int cmd_validate(std::vector<std::string> cases, bool all, bool json, bool list,
                 const std::vector<std::string>& sets, RunOptions opt) {
  if (list) {
    for (const auto* k : scenario::kinds())
      if (k->validation) std::cout << k->name << "\t" << k->summary << "\n";
    return 0;
  }
  if (all) {
    cases.clear();
    for (const auto* k : scenario::kinds())
      if (k->validation) cases.push_back(k->name);
  }
  if (cases.empty())
    throw InputError("validate", "name one or more cases, or --all (flapsim validate --list)");
  std::vector<scenario::Scenario> scs;  // check every name and override before running any
  for (const auto& c : cases) {
    const scenario::Kind* k = scenario::find_kind(c);
    if (!k || !k->validation)
      throw InputError("validate", "unknown validation case '" + c + "' (flapsim validate --list)");
    scs.push_back(scenario::default_scenario(*k, sets));
  }
  const std::string base = opt.out_dir;
  int failed = 0, code = 0;
  for (const auto& sc : scs) {
    opt.out_dir = base + "/" + sc.kind->name;
    RunReport rep = run_scenario(sc, opt);
    if (rep.status == "interrupted") {  // the remaining cases are not run
      std::cerr << "flapsim: " << sc.kind->name << ": " << rep.reason << "\n";
      return rep.exit_code;
    }
    const bool passed = rep.status == "ok" && rep.result.passed;
    failed += passed ? 0 : 1;
    code = std::max(code, passed ? 0 : rep.exit_code == 2 ? 2 : 1);
    if (json) {
      nlohmann::json j{{"case", sc.kind->name},
                       {"passed", passed},
                       {"metrics", rep.result.metrics},
                       {"reference", rep.result.reference},
                       {"wall_s", rep.wall_s}};
      if (rep.status != "ok") j["error"] = rep.reason;
      std::cout << j.dump() << std::endl;
    } else {
      std::cout << validate_block({sc.kind->name, "", sc.params.string("title"),
                                   resolve_threads(opt.threads), rep.wall_s, opt.out_dir, true},
                                  rep.result, passed, rep.status == "ok" ? "" : rep.reason)
                << std::flush;
    }
  }
  if (!json) {
    std::cout << (scs.size() - failed) << " passed, " << failed << " failed; outputs in " << base
              << "/CASE/ (summary.json: every result, full precision)\n";
  }
  return code;
}

int cmd_describe(const std::string& name) {
  if (name.empty()) {
    for (const auto* k : scenario::kinds())
      std::cout << k->name << (k->validation ? "  [validation]" : "") << "\t" << k->summary << "\n";
    return 0;
  }
  const scenario::Kind* k = scenario::find_kind(name);
  if (!k)
    throw InputError("describe",
                     "unknown scenario kind '" + name + "' (flapsim describe lists them)");
  std::cout << scenario::describe_kind(*k);
  return 0;
}

/// The size of a run (Kind::plan): grid, steps and memory, one line each.
void print_plan(const nlohmann::json& j) {
  auto gib = [](double b) { return b / (1024.0 * 1024.0 * 1024.0); };
  char buf[256];
  if (j.contains("grid")) {
    std::snprintf(buf, sizeof buf, "  flow grid  %d x %d x %d = %.0f nodes, h = %g m\n",
                  j["grid"][0].get<int>(), j["grid"][1].get<int>(), j["grid"][2].get<int>(),
                  j.value("nodes", 0.0), j.value("h_m", 0.0));
    std::cout << buf;
  }
  if (j.contains("steps")) {
    std::snprintf(buf, sizeof buf, "  steps      %ld of dt = %.4g s (%ld per period)\n",
                  j["steps"].get<long>(), j.value("dt_s", 0.0), j.value("steps_per_period", 0L));
    std::cout << buf;
  }
  if (j.contains("memory_estimate_B")) {
    std::snprintf(buf, sizeof buf, "  memory     about %.3g GiB", gib(j["memory_estimate_B"]));
    std::cout << buf;
    if (j.contains("memory_checkpoint_B")) {
      std::snprintf(buf, sizeof buf, ", %.3g GiB of it for checkpoints",
                    gib(j["memory_checkpoint_B"]));
      std::cout << buf;
    }
    if (j.contains("memory_available_B")) {
      std::snprintf(buf, sizeof buf, " (%.3g GiB available)", gib(j["memory_available_B"]));
      std::cout << buf;
    }
    std::cout << "\n";
  }
}

int cmd_check(const std::vector<std::string>& files, const std::vector<std::string>& sets) {
  for (const auto& f : files) {
    const scenario::Scenario sc = scenario::load_scenario(f, sets);
    const nlohmann::json plan = sc.kind->plan ? sc.kind->plan(sc.params) : nlohmann::json();
    std::cout << f << ": ok (kind " << sc.kind->name << ")\n";
    if (!plan.is_null()) print_plan(plan);
  }
  return 0;
}

int cmd_export_mjcf(const std::string& file, const std::vector<std::string>& sets,
                    const std::string& out) {
  const scenario::Scenario sc = scenario::load_scenario(file, sets);
  if (!sc.kind->export_mjcf)
    throw InputError(file,
                     "scenario kind '" + sc.kind->name + "' holds no multibody model to export");
  const std::string xml = sc.kind->export_mjcf(sc.params);
  if (out.empty() || out == "-") {
    std::cout << xml;
  } else {
    std::ofstream f(out);
    f << xml;
    if (!f) throw RunError(-1, "I/O", "cannot write " + out);
    std::cerr << "flapsim: wrote " << out << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  io::install_interrupt_handlers();
  CLI::App app{
      "flapsim: simulator of controlled flapping bird flight (multibody bird + vortex "
      "particle-mesh flow with immersed lifting lines)",
      "flapsim"};
  app.footer(kMainFooter);
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "log level on stderr: debug, info, warn, error")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));

  RunOptions ropt;
  std::string file;
  std::vector<std::string> sets;
  auto* run = app.add_subcommand("run", "run a scenario file into an output folder");
  run->footer(kRunFooter);
  std::string resume_dir;
  run->add_option("scenario", file, "scenario file (TOML)");
  run->add_option("--resume", resume_dir,
                  "continue the run in this output folder from its last checkpoint (its "
                  "scenario.resolved.toml; no scenario, --set or --out)");
  run->add_option("-o,--out", ropt.out_dir, "output folder (created; files in it are replaced)")
      ->capture_default_str();
  run->add_option("--set", sets, "override a key: --set section.key=value (repeatable)");
  run->add_option("-j,--threads", ropt.threads, "threads (default: all cores)");
  run->add_flag("-q,--quiet", ropt.quiet, "no progress line");
  bool no_plots = false;
  run->add_flag("--no-plots", no_plots, "do not draw PNGs");

  RunOptions vopt;
  vopt.out_dir = "out/validate";
  vopt.plots = false;
  std::vector<std::string> cases, vsets;
  bool all = false, json = false, list = false, vplots = false;
  auto* val =
      app.add_subcommand("validate", "run built-in validation cases against their references");
  val->footer(kValidateFooter);
  val->add_option("cases", cases, "case names (flapsim validate --list)");
  val->add_flag("--all", all, "run every validation case");
  val->add_flag("--json", json, "one JSON object per case on stdout");
  val->add_flag("--list", list, "list the cases and exit");
  val->add_flag("--quick", vopt.quick, "smallest resolutions only (cases that support it)");
  val->add_option("--set", vsets, "override a key of the case(s)");
  val->add_option("-o,--out", vopt.out_dir, "folder for the cases' outputs (one subfolder each)")
      ->capture_default_str();
  val->add_option("-j,--threads", vopt.threads, "threads (default: all cores)");
  val->add_flag("--plots", vplots, "draw PNGs for each case");
  val->add_flag("-q,--quiet", vopt.quiet, "no progress line");

  std::string kind_name;
  auto* desc = app.add_subcommand(
      "describe", "print a commented scenario template of a kind (no argument: list kinds)");
  desc->add_option("kind", kind_name, "scenario kind");
  desc->footer(
      "\nExample:\n  flapsim describe vortex-ring > my-ring.toml   # edit, then flapsim run "
      "my-ring.toml");

  int info_threads = 0;
  auto* info = app.add_subcommand("info", "version, build type, library versions, threads");
  info->add_option("-j,--threads", info_threads, "threads a run would use (default: all cores)");
  info->footer("\nExample:\n  flapsim info");

  std::vector<std::string> check_files, csets;
  auto* chk = app.add_subcommand("check", "validate scenario files without running them");
  chk->add_option("scenarios", check_files, "scenario files (TOML)")->required();
  chk->add_option("--set", csets, "override a key");
  chk->footer(
      "\nExample:\n  flapsim check scenarios/*.toml   # exit 2 with file:line: problem at the "
      "first bad one");

  std::string mjcf_file, mjcf_out;
  std::vector<std::string> msets;
  auto* mj =
      app.add_subcommand("export-mjcf", "write the bird's rigid skeleton as a MuJoCo MJCF file");
  mj->add_option("scenario", mjcf_file, "scenario file (TOML) of a kind with a multibody model")
      ->required();
  mj->add_option("-o,--out", mjcf_out, "output file (default: stdout)");
  mj->add_option("--set", msets, "override a key");
  mj->footer(
      "\nExample:\n  flapsim export-mjcf scenarios/ibis_gait.toml -o ibis.xml   # then: simulate "
      "ibis.xml (MuJoCo)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (!spdlog::get("flapsim")) spdlog::set_default_logger(spdlog::stderr_color_mt("flapsim"));
  spdlog::set_pattern("flapsim: %l: %v");
  spdlog::set_level(spdlog::level::from_str(log_level));

  try {
    if (*run) {
      ropt.plots = !no_plots;
      if (!resume_dir.empty()) {
        if (!file.empty() || !sets.empty() || run->count("--out") > 0)
          throw InputError("--resume " + resume_dir,
                           "a resumed run is the run in that folder: give no scenario file, "
                           "--set or --out with --resume");
        ropt.out_dir = resume_dir;
        ropt.resume = true;
        file = (std::filesystem::path(resume_dir) / "scenario.resolved.toml").string();
        if (!std::filesystem::exists(file))
          throw InputError(file, "no such file: --resume needs the output folder of a run");
      } else if (file.empty()) {
        throw InputError("run", "a scenario file is required (or --resume OUT)");
      }
      return cmd_run(file, sets, ropt);
    }
    if (*val) {
      vopt.plots = vplots;
      return cmd_validate(cases, all, json, list, vsets, vopt);
    }
    if (*desc) return cmd_describe(kind_name);
    if (*info) {
      std::cout << info_text(resolve_threads(info_threads));
      return 0;
    }
    if (*mj) return cmd_export_mjcf(mjcf_file, msets, mjcf_out);
    if (*chk) return cmd_check(check_files, csets);
  } catch (const InputError& e) {
    print_input_error(e);
    return 2;
  } catch (const RunError& e) {
    std::cerr << "flapsim: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "flapsim: error: internal: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace flapsim::app
