// The checks of the polar case (polar_checks.hpp).
#include "flapsim/validation/polar_checks.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "flapsim/core/error.hpp"
#include "flapsim/core/types.hpp"
#include "flapsim/polar/thin_airfoil.hpp"
#include "flapsim/polar/xfoil_file.hpp"

namespace flapsim::validation {
namespace {

namespace fs = std::filesystem;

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

}  // namespace

PolarCheck check_polar(const polar::TabulatedPolar& P, const PolarCheckSpec& spec) {
  PolarCheck r;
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
  r.nodes_checked = nodes;
  r.node_max_abs_error = node_err;
  r.reference["node_max_abs_error"] = "<= 1e-14 (weights exactly 0 or 1 at a node: round-off only)";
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
  r.continuity_ratio = worst / (smax * da);
  r.reference["continuity_ratio"] =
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
  r.ln_re_midpoint_max_error = lnre_err;
  r.reference["ln_re_midpoint_max_error"] =
      "<= 1e-12 (linear in ln Re: the mean of the two tables)";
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
      r.gap_checked = true;
      r.gap_cl = c;
      r.gap_outside = g;
      r.reference["gap_alpha_m7_outside"] = "0 (C_L between the -7.5 and -6.5 deg rows)";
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
  r.extension_counted = u1.extended() - u0.extended();
  r.extension_issued = n_out;
  r.re_below_counted = u1.re_below - u0.re_below;
  r.extension_edge_jump = edge_jump;
  r.reference["extension_edge_jump"] = "<= 1e-6 (blend starts at the edge value)";
  ok = ok && u1.extended() - u0.extended() == n_out && u1.re_below - u0.re_below == 1 &&
       edge_jump <= 1e-6;

  // 6. Malformed files.
  const std::string& bad_dir = spec.malformed_dir;
  int detected = 0;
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
    r.malformed_messages[m.file] =
        msg.substr(msg.find(m.file) == std::string::npos ? 0 : msg.find(m.file));
  }
  r.malformed_detected = detected;
  r.malformed_total = static_cast<int>(std::size(kMalformed));
  ok = ok && detected == static_cast<int>(std::size(kMalformed));

  // 7. Thin airfoil.
  polar::ThinAirfoil ta;
  ta.alpha0 = spec.thin_alpha0;
  const polar::ThinAirfoilPolar T(ta);
  double thin_err = 0;
  for (double a = -10; a <= 10; a += 0.5)
    thin_err = std::max(
        thin_err, std::abs(T.at(a * kDegToRad, 1e5).cl - 2 * kPi * (a * kDegToRad - ta.alpha0)));
  r.thin_airfoil_max_error = thin_err;
  ok = ok && thin_err <= 1e-13;

  std::sort(res.begin(), res.end());
  r.curve_re = res;
  r.passed = ok;
  return r;
}

}  // namespace flapsim::validation
