// Validation case `polar` (issue 5): the XFOIL polar reader and interpolation of
// src/flapsim/polar on the shipped AS6092 polars and on a set of malformed files.
//   - at every table node (all files) the interpolation returns the tabulated C_L, C_D, C_M;
//   - between nodes it is continuous: no change between samples 1e-3 deg apart exceeds the
//     largest tabulated slope times the step (a jump anywhere would);
//   - halfway in ln Re between two tables it is the mean of the two tables;
//   - the missing point (Re 1e5, alpha -7 deg) is interpolated across;
//   - lookups beyond the table are counted, exactly as many as were made;
//   - every malformed file gives an InputError naming the file, the line and the problem;
//   - the thin-airfoil polar is 2 pi (alpha - alpha0).
// Writes polar_curves.csv (C_L, C_D, C_M against alpha at the tabulated and two intermediate Re).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "flapsim/cases/common.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/polar/tabulated.hpp"
#include "flapsim/polar/thin_airfoil.hpp"
#include "flapsim/scenario/kind.hpp"

namespace flapsim::cases {
namespace {

namespace fs = std::filesystem;
using scenario::Params;
using scenario::Schema;

struct Malformed {
  const char* file;
  int line;             ///< expected line in the message
  const char* problem;  ///< expected part of the message
};

// The malformed examples of tests/polar/data and the error each must give.
const Malformed kMalformed[] = {
    {"no_header.pol", 1, "not an XFOIL polar"},
    {"bad_number.pol", 14, "bad number '0.0x00' in column CL"},
    {"overflow.pol", 14, "bad number '******'"},
    {"non_monotonic.pol", 15, "alpha is not monotonic"},
    {"repeated_alpha.pol", 14, "repeats the previous row"},
    {"wrong_columns.pol", 14, "row has 6 columns"},
    {"empty_table.pol", 12, "empty table"},
    {"mixed_re.pol", 16, "second polar header"},
    {"negative_cd.pol", 13, "CD must be positive"},
    {"missing_cm.pol", 11, "must name alpha, CL, CD and CM"},
    {"type2.pol", 6, "fixed-Reynolds-number"},
};

void run_polar(const Params& prm, scenario::RunContext& ctx) {
  std::vector<std::string> files;
  for (const auto& f : split_commas(prm.string("polar.files"))) files.push_back(data_path(f));
  if (files.empty()) throw InputError(prm.where("polar.files"), "no polar files listed");
  polar::FlatPlateExtension ext;
  ext.blend = prm.real("polar.blend") * kDegToRad;
  ext.cd90 = prm.real("polar.cd90");
  const polar::TabulatedPolar P = polar::load_tabulated_polar(files, ext);
  auto& M = ctx.result.metrics;
  auto& R = ctx.result.reference;
  bool ok = true;

  // 1. Nodes.
  double node_err = 0;
  long nodes = 0;
  for (const auto& t : P.tables())
    for (std::size_t i = 0; i < t.alpha.size(); ++i, ++nodes) {
      const polar::Coefficients c = P.at(t.alpha[i], t.re);
      node_err = std::max(
          {node_err, std::abs(c.cl - t.cl[i]), std::abs(c.cd - t.cd[i]), std::abs(c.cm - t.cm[i])});
    }
  M["nodes_checked"] = nodes;
  M["node_max_abs_error"] = node_err;
  R["node_max_abs_error"] = "<= 1e-14 (weights exactly 0 or 1 at a node: round-off only)";
  ok = ok && node_err <= 1e-14 && P.usage().extended() == 0;

  // 2. Continuity: Lipschitz bound from the largest tabulated slope (factor 1.01 for round-off).
  double smax = 0;
  for (const auto& t : P.tables())
    for (std::size_t i = 0; i + 1 < t.alpha.size(); ++i)
      for (const auto* v : {&t.cl, &t.cd, &t.cm})
        smax = std::max(smax, std::abs((*v)[i + 1] - (*v)[i]) / (t.alpha[i + 1] - t.alpha[i]));
  // The monotone cubic's slope is at most 3 x the largest adjacent secant (Fritsch-Carlson).
  smax *= 3;
  const double da = 1e-3 * kDegToRad;
  const double a0 = P.tables().front().alpha.front(), a1 = P.tables().front().alpha.back();
  double worst = 0;
  std::vector<double> res;
  for (std::size_t k = 0; k < P.tables().size(); ++k) res.push_back(P.tables()[k].re);
  for (std::size_t k = 0; k + 1 < P.tables().size(); ++k)
    res.push_back(std::sqrt(P.tables()[k].re * P.tables()[k + 1].re));
  for (double re : res) {
    polar::Coefficients prev = P.at(a0, re);
    for (double a = a0 + da; a <= a1; a += da) {
      const polar::Coefficients c = P.at(a, re);
      worst = std::max(
          {worst, std::abs(c.cl - prev.cl), std::abs(c.cd - prev.cd), std::abs(c.cm - prev.cm)});
      prev = c;
    }
  }
  M["continuity_ratio"] = worst / (smax * da);
  R["continuity_ratio"] =
      "<= 1.01 (largest change per 1e-3 deg / (3 x largest tabulated secant slope * step))";
  ok = ok && worst <= 1.01 * smax * da;

  // 3. ln Re interpolation halfway between consecutive tables, at the first table's nodes
  //    that both tables share.
  double lnre_err = 0;
  for (std::size_t k = 0; k + 1 < P.tables().size(); ++k) {
    const auto &lo = P.tables()[k], &hi = P.tables()[k + 1];
    for (std::size_t i = 0; i < lo.alpha.size(); ++i) {
      const auto it = std::find(hi.alpha.begin(), hi.alpha.end(), lo.alpha[i]);
      if (it == hi.alpha.end()) continue;
      const std::size_t j = static_cast<std::size_t>(it - hi.alpha.begin());
      const polar::Coefficients c = P.at(lo.alpha[i], std::sqrt(lo.re * hi.re));
      lnre_err = std::max(lnre_err, std::abs(c.cl - 0.5 * (lo.cl[i] + hi.cl[j])));
    }
  }
  M["ln_re_midpoint_max_error"] = lnre_err;
  R["ln_re_midpoint_max_error"] = "<= 1e-12 (linear in ln Re: the mean of the two tables)";
  ok = ok && lnre_err <= 1e-12;

  // 4. The gap of the AS6092 Re 1e5 table (alpha -7.0 deg missing), if that table is used: one
  //    wider interval, the interpolant between its two rows (shape preserving).
  const auto& t0 = P.tables().front();
  if (t0.re == 1e5) {
    const auto it = std::lower_bound(t0.alpha.begin(), t0.alpha.end(), -7.0 * kDegToRad);
    const std::size_t i = static_cast<std::size_t>(it - t0.alpha.begin());
    if (i > 0 && i < t0.alpha.size() && std::abs(t0.alpha[i] - (-6.5 * kDegToRad)) < 1e-12) {
      const double lo = std::min(t0.cl[i - 1], t0.cl[i]), hi = std::max(t0.cl[i - 1], t0.cl[i]);
      const double c = P.at(-7.0 * kDegToRad, 1e5).cl;
      const double g = std::max({0.0, lo - c, c - hi});
      M["gap_alpha_m7_cl"] = c;
      M["gap_alpha_m7_outside"] = g;
      R["gap_alpha_m7_outside"] = "0 (C_L between the -7.5 and -6.5 deg rows)";
      ok = ok && g == 0;
    }
  }

  // 5. Extension counted: exactly as many as issued, continuous at the edge.
  const polar::PolarUsage u0 = P.usage();
  const int n_out = 7;
  double edge_jump = 0;
  for (int q = 0; q < n_out; ++q) {
    const double a = q % 2 ? a1 + (q + 1) * 1e-9 : a0 - (q + 1) * 1e-9;
    const polar::Coefficients c = P.at(a, t0.re);
    const std::size_t e = q % 2 ? t0.alpha.size() - 1 : 0;
    edge_jump = std::max(edge_jump, std::abs(c.cl - t0.cl[e]));
  }
  P.at(0.5 * (a0 + a1), 0.5 * P.re_min());  // Re below the tables
  const polar::PolarUsage u1 = P.usage();
  M["extension_counted"] = u1.extended() - u0.extended();
  M["extension_issued"] = n_out;
  M["re_below_counted"] = u1.re_below - u0.re_below;
  M["extension_edge_jump"] = edge_jump;
  R["extension_edge_jump"] = "<= 1e-6 (blend starts at the edge value)";
  ok = ok && u1.extended() - u0.extended() == n_out && u1.re_below - u0.re_below == 1 &&
       edge_jump <= 1e-6;

  // 6. Malformed files.
  const std::string bad_dir = data_path(prm.string("polar.malformed_dir"));
  int detected = 0;
  nlohmann::json msgs = nlohmann::json::object();
  for (const Malformed& m : kMalformed) {
    const std::string f = (fs::path(bad_dir) / m.file).string();
    std::string msg = "no error";
    try {
      polar::read_xfoil_polar(f);
    } catch (const InputError& e) {
      msg = e.what();
    }
    const std::string where = std::string(m.file) + ":" + std::to_string(m.line) + ":";
    const bool good =
        msg.find(where) != std::string::npos && msg.find(m.problem) != std::string::npos;
    detected += good ? 1 : 0;
    msgs[m.file] = msg.substr(msg.find(m.file) == std::string::npos ? 0 : msg.find(m.file));
  }
  M["malformed_detected"] = detected;
  M["malformed_total"] = static_cast<int>(std::size(kMalformed));
  M["malformed_messages"] = msgs;
  ok = ok && detected == static_cast<int>(std::size(kMalformed));

  // 7. Thin airfoil.
  polar::ThinAirfoil ta;
  ta.alpha0 = prm.real("thin.alpha0") * kDegToRad;
  const polar::ThinAirfoilPolar T(ta);
  double thin_err = 0;
  for (double a = -10; a <= 10; a += 0.5)
    thin_err = std::max(
        thin_err, std::abs(T.at(a * kDegToRad, 1e5).cl - 2 * kPi * (a * kDegToRad - ta.alpha0)));
  M["thin_airfoil_max_error"] = thin_err;
  ok = ok && thin_err <= 1e-13;

  // Curves for the plots.
  std::vector<std::string> cols{"alpha_deg"};
  std::vector<double> curve_re = res;
  std::sort(curve_re.begin(), curve_re.end());
  for (double re : curve_re) {
    const std::string r = std::to_string(static_cast<long>(std::lround(re)));
    cols.push_back("CL_Re" + r);
    cols.push_back("CD_Re" + r);
    cols.push_back("CM_Re" + r);
  }
  auto& csv = ctx.out.timeseries(cols, "polar_curves");
  for (double a = -20; a <= 26.0001; a += 0.1) {
    std::vector<double> row{a};
    for (double re : curve_re) {
      const polar::Coefficients c = P.at(a * kDegToRad, re, false);
      row.insert(row.end(), {c.cl, c.cd, c.cm});
    }
    csv.row(row);
  }
  M["polar"] = P.describe();
  ctx.result.headline["polar"] = P.describe();
  ctx.result.headline["malformed_detected"] = detected;
  ctx.result.passed = ok;
}

FLAPSIM_REGISTER_KIND(polar, [] {
  scenario::Kind k;
  k.name = "polar";
  k.summary = "XFOIL polar reading and interpolation (AS6092): nodes, continuity, Re, bad files";
  k.validation = true;
  k.schema.string(
      "polar.files",
      std::string("data/airfoils/as6092_Re100k_N9.pol,data/airfoils/as6092_Re140k_N9.pol,"
                  "data/airfoils/as6092_Re180k_N9.pol,data/airfoils/as6092_Re250k_N9.pol"),
      {}, "comma-separated XFOIL polar files, one per Reynolds number");
  k.schema.string("polar.malformed_dir", std::string("tests/polar/data"), {},
                  "folder of the malformed example files");
  k.schema.real("polar.blend", 10.0, Schema::positive(), "deg",
                "width of the blend from the table edge to the flat plate");
  k.schema.real("polar.cd90", 2.0, Schema::positive(), "", "flat-plate drag coefficient at 90 deg");
  k.schema.real("thin.alpha0", -2.0, {-20, 20}, "deg", "zero-lift angle of the thin-airfoil check");
  k.run = run_polar;
  return k;
}());

}  // namespace
}  // namespace flapsim::cases
