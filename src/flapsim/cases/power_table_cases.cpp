// Scenario kind `power-table` (paper section 5.3, tables 2-3): the trimmed power and cost of
// transport COT = P / (W V) at the speeds of power.speeds (14, 15, 16 m/s), for the default lift
// model and the paper's quasi-steady polar, beside the paper's values and the allometric
// minimum power and COT of table 2 for the bird's mass. Each value is one free flight of
// ibis-trim's kind (cases/flight.hpp) at flow.speed = V: held, released, trimmed by the loops,
// the means of the last power.check_periods periods. The power is the wing joints' (section
// 4.2: sum tau q-dot, negative parts included); it contains what the feather dampers dissipate,
// which is given apart, with the work done on the air. Outputs: power_table.csv,
// power_table.md, plots/power_table.png. docs/control.md.
// Checkpoints (output.checkpoint_every): the flight in progress writes its own
// (checkpoint_timeseries_<tag>.bin, cases/flight.hpp); after each flight the entries of the
// flights done go to checkpoint_power_table.bin and the flight's own is removed. A resumed table
// takes the flights done from it and resumes the one in progress from its checkpoint.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flapsim/cases/flight.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/coupling/checkpoint.hpp"
#include "flapsim/io/checkpoint.hpp"
#include "flapsim/io/output.hpp"

namespace flapsim::cases {
namespace {

namespace cp = flapsim::coupling;
using scenario::Params;
using scenario::Schema;

constexpr std::array<double, 4> kTableGait = {4.15, 4, 28.1, 38.4};  // as ibis-trim

void power_keys(Schema& s) {
  flight_keys(s, kTableGait, 4);
  // The pitch held: freed, the flights off the design speed drift in pitch and gait through
  // the 20 free periods and the quasi-steady one at 14 m/s is lost (docs/control.md,
  // "Power table").
  s.set_default("control.free", std::string("x-z"));
  // The loops of the speed step (speed_step_cases.cpp): off the design speed the
  // pseudo-inverse over all four parameters drifts along A_sY, where S's thrust does not hold,
  // and the sink-rate damping placed in the v_Z loop (docs/control.md, "Power table").
  s.set_default("control.allocate", std::string("hold-A_sY"));
  s.set_default("control.vz_damping", 4.5);
  // No frozen-wake picture (figure 12 is of the trimmed wake): its slabs, kept for every
  // period, would make a long run's memory and checkpoints grow by 4 MB per period.
  s.set_default("wake.frozen", false);
  s.reals("power.speeds", std::vector<double>{14, 15, 16}, -1, {5, 30}, "m/s",
          "flight speeds of the table (each: flow.speed of one trimmed flight)");
  s.string("power.stall", std::string("both"), {"both", "separation-lag", "quasi-steady"},
           "lift models of the table (polar.stall of each flight)");
  s.integer("power.free_periods", 20, {2, 10000}, "periods flown free in each flight");
  s.integer("power.check_periods", 4, {1, 1000}, "the last periods averaged for the table");
  s.real("tolerance.velocity", 0.05, Schema::positive(), "m/s",
         "|mean v_X|, |mean v_Z| of the averaged periods <= this for a value to count as trimmed");
}

/// Table 3 of the paper (its free flights at 14, 15, 16 m/s).
struct PaperValue {
  double V, P, COT;
};
constexpr PaperValue kPaper[3] = {{14, 26.66, 0.1618}, {15, 33.79, 0.1914}, {16, 38.63, 0.2051}};
const PaperValue* paper_at(double V) {
  for (const PaperValue& v : kPaper)
    if (std::abs(v.V - V) < 1e-9) return &v;
  return nullptr;
}

struct Entry {
  std::string stall;
  double V = 0;
  bool trimmed = false;
  std::string detail;
  cp::PeriodMean mean;
  double W = 0;
  double COT() const { return mean.P / (W * V); }
};

const char* const kTableCheckpoint = "checkpoint_power_table.bin";

/// The entries of the flights done, as checkpoint_power_table.bin (replaced atomically).
void save_table(const std::vector<Entry>& table, io::Output& out) {
  const std::string path = out.path(kTableCheckpoint);
  auto w = io::CheckpointWriter::to_file(path, out.program(), out.scenario_hash());
  w.i64("table/entries", std::int64_t(table.size()));
  for (std::size_t i = 0; i < table.size(); ++i) {
    Entry e = table[i];
    const std::string name = "table/" + std::to_string(i);
    cp::Archive a;
    a(e.V), a(e.trimmed), a(e.W);
    cp::visit(a, e.mean);
    a.save(w, name + "/values");
    w.str(name + "/stall", e.stall);
    w.str(name + "/detail", e.detail);
  }
  w.commit(path);
}

/// The entries of a resumed table (none without its checkpoint). InputError for a checkpoint of
/// another flapsim or scenario, or a damaged one.
std::vector<Entry> load_table(io::Output& out) {
  const std::string path = out.path(kTableCheckpoint);
  if (!std::filesystem::exists(path)) return {};
  const io::CheckpointReader r = io::CheckpointReader::open(path);
  if ((!out.program().empty() && r.program() != out.program()) ||
      r.scenario_hash() != out.scenario_hash())
    throw InputError(path, "written by " + r.program() +
                               " for another scenario or flapsim than this run's: a run resumes "
                               "only with its own (run it again without --resume)");
  const std::int64_t n = r.i64_1("table/entries");
  if (n < 0 || n > 1000000) throw InputError(path, "checkpoint: bad number of table entries");
  std::vector<Entry> table(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < table.size(); ++i) {
    Entry& e = table[i];
    const std::string name = "table/" + std::to_string(i);
    cp::Archive a(r, name + "/values");
    a(e.V), a(e.trimmed), a(e.W);
    cp::visit(a, e.mean);
    a.done();
    e.stall = r.str(name + "/stall");
    e.detail = r.str(name + "/detail");
  }
  out.summary()["resumed"]["power_table"] = {{"flights_done", n}};
  return table;
}

void run_power_table(const Params& p, scenario::RunContext& ctx) {
  std::vector<std::string> models;
  if (p.string("power.stall") != "quasi-steady") models.push_back("separation-lag");
  if (p.string("power.stall") != "separation-lag") models.push_back("quasi-steady");
  const int hold = static_cast<int>(p.integer("control.hold_periods"));
  const int free = static_cast<int>(p.integer("power.free_periods"));
  const int nchk = std::min<int>(static_cast<int>(p.integer("power.check_periods")), free);
  const double tol = p.real("tolerance.velocity");
  const bool checkpoints = p.integer("output.checkpoint_every") > 0;
  const std::vector<Entry> done = ctx.out.resuming() ? load_table(ctx.out) : std::vector<Entry>{};
  if (done.size() > models.size() * p.reals("power.speeds").size())
    throw InputError(ctx.out.path(kTableCheckpoint), "checkpoint: more flights than the table's");
  std::vector<Entry> table;
  for (const std::string& model : models)
    for (double V : p.reals("power.speeds")) {
      Params q = p;
      q.set("flow.speed", V, "power-table");
      q.set("polar.stall", model, "power-table");
      char tag[64];
      std::snprintf(tag, sizeof tag, "%s_%gms", model == "quasi-steady" ? "qs" : "lag", V);
      const std::string series = std::string("timeseries_") + tag;
      const std::string flight_checkpoint = ctx.out.path(cp::checkpoint_file(series));
      if (table.size() < done.size()) {  // done before the run was stopped
        const Entry& e = done[table.size()];
        if (e.stall != model || e.V != V)
          throw InputError(ctx.out.path(kTableCheckpoint), "checkpoint: another table's flights");
        table.push_back(e);
        std::filesystem::remove(flight_checkpoint);  // left if the run stopped right after it
        continue;
      }
      FlightPlan plan;
      plan.hold_periods = hold;
      plan.hold_trim = q.boolean("control.hold_trim");
      plan.periods = hold + free;
      plan.series = std::string("flight_") + tag;
      const double theta_ref = q.real("control.theta_ref") * kDegToRad;
      plan.reference = [theta_ref](double) { return control::LongitudinalState{0, 0, theta_ref}; };
      cp::RunSpec spec = flight_run_spec(q, std::string("power-table ") + tag, plan.periods);
      spec.output.full = false;  // the means are the result
      spec.output.series = series;
      spec.diagnostics = {};
      const FlightResult f = fly(q, spec, plan, ctx);
      Entry e;
      e.stall = model, e.V = V, e.W = f.ref.weight;
      const bool flew = flew_all(f, plan);
      e.mean = mean_of_last(f, nchk);
      double vmax = 0;
      for (int k = 0; flew && k < nchk; ++k) {
        const cp::PeriodMean& m = f.periods[f.periods.size() - 1 - k].mean;
        vmax = std::max({vmax, std::abs(m.vX), std::abs(m.vZ)});
      }
      e.trimmed = flew && vmax <= tol;
      e.detail = flew ? fmt("largest mean speed %.3g m/s", vmax) : f.run.status_detail;
      table.push_back(e);
      if (checkpoints) {  // the flight is in the table's checkpoint: its own is not needed
        save_table(table, ctx.out);
        std::filesystem::remove(flight_checkpoint);
      }
    }

  // The table: CSV, markdown, summary; the allometric values of table 2 for the bird's mass.
  const double m = table.empty() ? 1.2 : table[0].W / p.real("gravity");
  const double P_norberg = 10.9 * std::pow(m, 1.19), P_butler = 50.7 * std::pow(m, 0.72);
  const double COT_norberg = 0.105 * std::pow(m, -0.036), COT_butler = 0.2053 * std::pow(m, -0.3);
  io::CsvWriter& csv = ctx.out.timeseries(
      {"speed_m_s", "quasi_steady", "trimmed", "P_W", "P_aero_W", "P_dampers_W", "COT", "P_paper_W",
       "COT_paper", "P_ratio", "vX_m_s", "vZ_m_s", "theta_deg"},
      "power_table");
  std::string md =
      "| lift model | V (m/s) | P (W) | air (W) | dampers (W) | COT | paper P (W) | paper COT | "
      "P / paper | trimmed |\n|---|---|---|---|---|---|---|---|---|---|\n";
  auto& H = ctx.result.headline;
  auto& R = ctx.result;
  H["table"] = nlohmann::json::array();
  for (const Entry& e : table) {
    const PaperValue* pv = paper_at(e.V);
    const double ratio = pv ? e.mean.P / pv->P : std::nan("");
    csv.row({e.V, e.stall == "quasi-steady" ? 1.0 : 0.0, e.trimmed ? 1.0 : 0.0, e.mean.P,
             e.mean.P_aero, e.mean.P_dampers, e.COT(), pv ? pv->P : std::nan(""),
             pv ? pv->COT : std::nan(""), ratio, e.mean.vX, e.mean.vZ, e.mean.theta * kRadToDeg});
    char row[400];
    std::snprintf(row, sizeof row, "| %s | %g | %.2f | %.2f | %.2f | %.4f | %s | %s | %s | %s |\n",
                  e.stall.c_str(), e.V, e.mean.P, e.mean.P_aero, e.mean.P_dampers, e.COT(),
                  pv ? fmt("%.2f", pv->P).c_str() : "-", pv ? fmt("%.4f", pv->COT).c_str() : "-",
                  pv ? fmt("%.2f", ratio).c_str() : "-", e.trimmed ? "yes" : e.detail.c_str());
    md += row;
    H["table"].push_back({{"stall", e.stall},
                          {"speed_m_s", e.V},
                          {"trimmed", e.trimmed},
                          {"detail", e.detail},
                          {"P_W", e.mean.P},
                          {"P_aero_W", e.mean.P_aero},
                          {"P_dampers_W", e.mean.P_dampers},
                          {"COT", e.COT()},
                          {"P_paper_W", pv ? nlohmann::json(pv->P) : nlohmann::json()},
                          {"P_ratio", pv ? nlohmann::json(ratio) : nlohmann::json()}});
    R.add_row(fmt("P at %g m/s, ", e.V) + e.stall, e.mean.P, "W",
              fmt("COT %.4f", e.COT()) +
                  (pv ? fmt(", paper %.2f W (ratio %.2f)", pv->P, ratio) : std::string()) +
                  (e.trimmed ? "" : "; NOT trimmed: " + e.detail));
  }
  md += fmt("\nAllometric (table 2, m = %.3g kg): Norberg P_min %.2f W, COT_min %.4f; ", m,
            P_norberg, COT_norberg) +
        fmt("Butler P_min %.2f W, COT_min %.4f.\n", P_butler, COT_butler);
  {
    std::ofstream f(ctx.out.path("power_table.md"));
    f << md;
    if (!f) throw RunError(-1, "I/O", "cannot write " + ctx.out.path("power_table.md"));
  }
  H["allometric"] = {{"mass_kg", m},
                     {"norberg_P_min_W", P_norberg},
                     {"butler_P_min_W", P_butler},
                     {"norberg_COT_min", COT_norberg},
                     {"butler_COT_min", COT_butler}};
  // Checks: every flight trimmed; the power rises with the speed for each lift model.
  bool all = true, rising = true;
  std::string why;
  for (std::size_t i = 0; i < table.size(); ++i) {
    all = all && table[i].trimmed;
    if (i > 0 && table[i].stall == table[i - 1].stall && table[i].V > table[i - 1].V &&
        !(table[i].mean.P > table[i - 1].mean.P)) {
      rising = false;
      why += fmt("%g -> %g m/s ", table[i - 1].V, table[i].V) + table[i].stall + "; ";
    }
  }
  R.check("every flight trimmed", all, fmt("tolerance %.3g m/s on the averaged periods", tol));
  R.check("power rising with speed", rising, why.empty() ? "for each lift model" : why);
  ctx.result.reference = {
      {"table 3", "26.66 / 33.79 / 38.63 W and COT 0.162 / 0.191 / 0.205 at 14 / 15 / 16 m/s"},
      {"table 2",
       "Norberg P_min 10.9 m^1.19, COT 0.105 m^-0.036; Butler 50.7 m^0.72, "
       "0.2053 m^-0.3"}};
}

}  // namespace

FLAPSIM_REGISTER_KIND(power_table, [] {
  scenario::Kind k;
  k.name = "power-table";
  k.summary = "Trimmed power and cost of transport at 14, 15, 16 m/s against table 3";
  k.validation = true;
  power_keys(k.schema);
  k.run = run_power_table;
  k.resumable = true;
  k.plan = [](const Params& p) {
    return coupled_plan(p,
                        int(p.integer("control.hold_periods") + p.integer("power.free_periods")));
  };
  k.plot_scripts = std::vector<std::string>({"plot_power.py"});
  return k;
}());

}  // namespace flapsim::cases
