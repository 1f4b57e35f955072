// Validation case `polar`: the XFOIL polar reader and interpolation of src/flapsim/polar on the
// shipped AS6092 polars and on a set of malformed files (the checks: validation/polar_checks.hpp).
// Writes polar_curves.csv (C_L, C_D, C_M against alpha at the tabulated and the ln-Re midpoint
// Reynolds numbers).
#include <cmath>
#include <string>
#include <vector>

#include "flapsim/cases/common.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"
#include "flapsim/io/output.hpp"
#include "flapsim/polar/tabulated.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/validation/polar_checks.hpp"

namespace flapsim::cases {
namespace {

using scenario::Params;
using scenario::Schema;

void run_polar(const Params& prm, scenario::RunContext& ctx) {
  std::vector<std::string> files;
  for (const auto& f : split_commas(prm.string("polar.files"))) files.push_back(data_path(f));
  if (files.empty()) throw InputError(prm.where("polar.files"), "no polar files listed");
  polar::FlatPlateExtension ext;
  ext.blend = prm.real("polar.blend") * kDegToRad;
  ext.cd90 = prm.real("polar.cd90");
  const polar::TabulatedPolar P = polar::load_tabulated_polar(files, ext);
  validation::PolarCheckSpec spec;
  spec.malformed_dir = data_path(prm.string("polar.malformed_dir"));
  spec.thin_alpha0 = prm.real("thin.alpha0") * kDegToRad;
  const validation::PolarCheck r = validation::check_polar(P, spec);

  auto& M = ctx.result.metrics;
  M["nodes_checked"] = r.nodes_checked;
  M["node_max_abs_error"] = r.node_max_abs_error;
  M["continuity_ratio"] = r.continuity_ratio;
  M["ln_re_midpoint_max_error"] = r.ln_re_midpoint_max_error;
  if (r.gap_checked) {
    M["gap_alpha_m7_cl"] = r.gap_cl;
    M["gap_alpha_m7_outside"] = r.gap_outside;
  }
  M["extension_counted"] = r.extension_counted;
  M["extension_issued"] = r.extension_issued;
  M["re_below_counted"] = r.re_below_counted;
  M["extension_edge_jump"] = r.extension_edge_jump;
  M["malformed_detected"] = r.malformed_detected;
  M["malformed_total"] = r.malformed_total;
  M["malformed_messages"] = r.malformed_messages;
  M["thin_airfoil_max_error"] = r.thin_airfoil_max_error;
  for (const auto& [key, bound] : r.reference) ctx.result.reference[key] = bound;

  // Curves for the plots.
  std::vector<std::string> cols{"alpha_deg"};
  for (double re : r.curve_re) {
    const std::string s = std::to_string(static_cast<long>(std::lround(re)));
    cols.push_back("CL_Re" + s);
    cols.push_back("CD_Re" + s);
    cols.push_back("CM_Re" + s);
  }
  auto& csv = ctx.out.timeseries(cols, "polar_curves");
  for (double a = -20; a <= 26.0001; a += 0.1) {
    std::vector<double> row{a};
    for (double re : r.curve_re) {
      const polar::Coefficients c = P.at(a * kDegToRad, re, false);
      row.insert(row.end(), {c.cl, c.cd, c.cm});
    }
    csv.row(row);
  }
  M["polar"] = P.describe();
  ctx.result.headline["polar"] = P.describe();
  ctx.result.headline["malformed_detected"] = r.malformed_detected;
  ctx.result.passed = r.passed;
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
