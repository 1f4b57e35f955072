// Validation cases of the FFT Poisson solver (src/flapsim/vpm/poisson.hpp), run by `flapsim
// validate` and `flapsim run`. Both run the convergence study of validation/poisson_convergence.hpp
// (the same code as tests/vpm/poisson_test.cpp):
//   poisson-blob    compact C-infinity bump (validation/poisson_fields.hpp), fully unbounded:
//                   relative max/L2 velocity and stream-function errors at each N and the order
//                   between the two finest N, per kernel; passes when the L2 velocity and psi
//                   orders reach validation::required_order (1.9 / 3.8 / 5.5 / 7.0 for
//                   Hej2 / Hej4 / Hej6 / Hej8).
//   poisson-column  straight column with a compact C-infinity core, unbounded in x, y and
//                   periodic in z: the same for the velocity, kernels Hej2 / Hej4 / Hej6.
// Each writes convergence.csv (kernel order, N, errors).
#include <string>
#include <vector>

#include "flapsim/io/output.hpp"
#include "flapsim/scenario/kind.hpp"
#include "flapsim/validation/poisson_convergence.hpp"

namespace flapsim::cases {
namespace {

using scenario::Params;
using scenario::Schema;
using namespace flapsim::vpm;
using namespace flapsim::validation;

void run_study(StudyField field, const std::vector<GreenKernel>& kernels, const Params& p,
               scenario::RunContext& ctx) {
  std::vector<int> ns;
  for (auto n : p.integers("poisson.resolutions")) ns.push_back(int(n));
  if (ctx.quick && ns.size() > 2) ns.erase(ns.begin(), ns.end() - 2);  // the orders' two
  const bool blob = field == StudyField::BumpBlob;
  auto& csv = ctx.out.timeseries(
      {"kernel_order", "n", "u_err_max", "u_err_l2", "psi_err_max", "psi_err_l2"}, "convergence");
  bool passed = true;
  const std::vector<Study> studies = convergence_studies(field, kernels, ns, FftPlanner::Estimate);
  for (const Study& s : studies) {
    const std::string name = to_string(s.kernel);
    auto& m = ctx.result.metrics[name];
    for (const StudyPoint& pt : s.points) {
      csv.row({double(order(s.kernel)), double(pt.n), pt.u.max_rel, pt.u.l2_rel, pt.psi.max_rel,
               pt.psi.l2_rel});
      // (Built with += rather than "N" + to_string: GCC 12's -Wrestrict false positive.)
      std::string key = "N";
      key += std::to_string(pt.n);
      auto& e = m[key];
      e["u_err_max"] = pt.u.max_rel;
      e["u_err_l2"] = pt.u.l2_rel;
      if (blob) {
        e["psi_err_max"] = pt.psi.max_rel;
        e["psi_err_l2"] = pt.psi.l2_rel;
      }
    }
    m["order_u_l2"] = s.order_u_l2;
    m["order_u_max"] = s.order_u_max;
    if (blob) m["order_psi_l2"] = s.order_psi_l2;
    ctx.result.reference[name]["min_order"] = required_order(s.kernel);
    const bool ok = reaches_required_order(s);
    m["passed"] = ok;
    passed = passed && ok;
    ctx.result.headline["order_u_l2_" + name] = s.order_u_l2;
  }
  ctx.result.reference["orders_between"] = "the two finest resolutions (log2 of the error ratio)";
  ctx.result.reference["errors"] = "relative: max|u-u_ref|/max|u_ref|, ||u-u_ref||_2/||u_ref||_2";
  ctx.result.passed = passed;
}

void common_keys(Schema& s) {
  s.integers("poisson.resolutions", std::vector<std::int64_t>{32, 64, 128}, -1, {8, 1024},
             "nodes per unbounded axis, each twice the previous (--quick: the last two)");
}

FLAPSIM_REGISTER_KIND(poisson_blob, [] {
  scenario::Kind k;
  k.name = "poisson-blob";
  k.summary = "Poisson solver, compact C-infinity bump, fully unbounded: errors and orders";
  k.validation = true;
  common_keys(k.schema);
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    run_study(StudyField::BumpBlob,
              {GreenKernel::Hej2, GreenKernel::Hej4, GreenKernel::Hej6, GreenKernel::Hej8}, p, ctx);
  };
  return k;
}());

FLAPSIM_REGISTER_KIND(poisson_column, [] {
  scenario::Kind k;
  k.name = "poisson-column";
  k.summary = "Poisson solver, straight vortex column periodic in z: errors and orders";
  k.validation = true;
  common_keys(k.schema);
  k.run = [](const Params& p, scenario::RunContext& ctx) {
    run_study(StudyField::Column, {GreenKernel::Hej2, GreenKernel::Hej4, GreenKernel::Hej6}, p,
              ctx);
  };
  return k;
}());

}  // namespace
}  // namespace flapsim::cases
