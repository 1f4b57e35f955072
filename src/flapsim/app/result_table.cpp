#include "flapsim/app/result_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace flapsim::app {

namespace {

/// Unit suffixes of headline keys and how the table writes them (longest first: "_rad_s"
/// before "_s", "_kg_m2" before "_m2").
constexpr std::array<std::pair<const char*, const char*>, 27> kUnitSuffixes{{
    {"_rad_per_s", "rad/s"},
    {"_m_per_s", "m/s"},
    {"_kg_m2", "kg m^2"},
    {"_kg_m3", "kg/m^3"},
    {"_rad_s", "rad/s"},
    {"_deg_s", "deg/s"},
    {"_m_s", "m/s"},
    {"_per_s", "/s"},
    {"_N_m", "N m"},
    {"_deg", "deg"},
    {"_rad", "rad"},
    {"_rel", "relative"},
    {"_pct", "%"},
    {"_Nm", "N m"},
    {"_m2", "m^2"},
    {"_m3", "m^3"},
    {"_Hz", "Hz"},
    {"_kg", "kg"},
    {"_Pa", "Pa"},
    {"_N", "N"},
    {"_W", "W"},
    {"_J", "J"},
    {"_m", "m"},
    {"_s", "s"},
    {"_g", "g"},
    {"_K", "K"},
    {"_V", "V"},
}};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string pad_right(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : s + std::string(w - s.size(), ' ');
}

std::string pad_left(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : std::string(w - s.size(), ' ') + s;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string o;
  for (const auto& s : v) o += (o.empty() ? "" : sep) + s;
  return o;
}

/// Wall time: 3 significant digits, whole seconds from 1000 s on.
std::string format_wall(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 1000 ? "%.3g s" : "%.0f s", s);
  return buf;
}

/// Names in dir (not recursive) whose extension is ext (or any regular file if ext is empty).
std::vector<std::string> files_in(const fs::path& dir, const std::string& ext) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file(ec) && (ext.empty() || e.path().extension() == ext))
      out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// "fields/a.pvd, fields/b.pvd (ParaView)" wrapped into lines of at most `width` characters;
/// at most `max` names, then "... (N in all)".
std::vector<std::string> listing(const std::string& prefix, const std::vector<std::string>& names,
                                 std::size_t max, const std::string& suffix, std::size_t width) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < names.size() && i < max; ++i) items.push_back(prefix + names[i]);
  if (names.size() > max) items.push_back("... (" + std::to_string(names.size()) + " in all)");
  std::vector<std::string> lines{""};
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string item = items[i] + (i + 1 < items.size() ? "," : suffix);
    if (!lines.back().empty() && lines.back().size() + 1 + item.size() > width) lines.push_back("");
    lines.back().append(lines.back().empty() ? "" : " ").append(item);
  }
  return lines;
}

}  // namespace

std::string format_value(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  if (v == std::floor(v) && std::abs(v) < 1e7)
    std::snprintf(buf, sizeof buf, "%.0f", v == 0 ? 0.0 : v);  // no "-0"
  else if (std::abs(v) >= 1e4 && std::abs(v) < 1e7)
    std::snprintf(buf, sizeof buf, "%.0f", v);  // 12346 reads better than 1.235e+04
  else
    std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::pair<std::string, std::string> split_unit(const std::string& key) {
  for (const auto& [suffix, unit] : kUnitSuffixes) {
    const std::string s = suffix;
    if (key.size() > s.size() && ends_with(key, s))
      return {key.substr(0, key.size() - s.size()), unit};
  }
  return {key, ""};
}

std::vector<scenario::ResultRow> rows_from_headline(const nlohmann::json& headline) {
  std::vector<scenario::ResultRow> rows;
  if (!headline.is_object()) return rows;
  for (const auto& [key, v] : headline.items()) {
    if (v.is_number()) {
      auto [label, unit] = split_unit(key);
      rows.push_back({label, v.get<double>(), unit, {}, {}});
    } else if (v.is_string()) {
      rows.push_back({key, 0.0, {}, {}, v.get<std::string>()});
    } else if (v.is_boolean()) {
      rows.push_back({key, 0.0, {}, {}, v.get<bool>() ? "true" : "false"});
    }
  }
  return rows;
}

std::vector<std::string> nested_keys(const nlohmann::json& headline) {
  std::vector<std::string> keys;
  if (!headline.is_object()) return keys;
  for (const auto& [key, v] : headline.items())
    if (v.is_object() || v.is_array()) keys.push_back(key);
  return keys;
}

std::vector<scenario::ResultRow> result_rows(const scenario::Result& result) {
  return result.table.empty() ? rows_from_headline(result.headline) : result.table;
}

std::string format_rows(const std::vector<scenario::ResultRow>& rows, const std::string& indent) {
  constexpr std::size_t kShortText = 12;  // longer text values start at the value column
  std::vector<std::string> values;
  std::size_t wl = 0, wv = 0, wu = 0;
  for (const auto& r : rows) {
    values.push_back(r.text.empty() ? format_value(r.value) : r.text);
    wl = std::max(wl, r.label.size());
    if (values.back().size() <= kShortText) wv = std::max(wv, values.back().size());
    wu = std::max(wu, r.unit.size());
  }
  std::string out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    // Built by appending (operator+ on temporaries trips GCC 12's -Wrestrict false positive).
    std::string line = indent;
    line.append(pad_right(r.label, wl)).append("  ");
    line.append(values[i].size() <= kShortText ? pad_left(values[i], wv) : values[i]);
    if (!r.note.empty())
      line.append(" ").append(pad_right(r.unit, wu)).append("  ").append(r.note);
    else if (!r.unit.empty())
      line.append(" ").append(r.unit);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

std::string verdict(const scenario::Result& result) {
  if (result.passed) return "PASS";
  std::vector<std::string> failed;
  for (const auto& c : result.checks)
    if (!c.passed) failed.push_back(c.detail.empty() ? c.name : c.name + ": " + c.detail);
  return failed.empty() ? "FAIL" : "FAIL (" + join(failed, "; ") + ")";
}

std::vector<std::string> output_lines(const std::string& out_dir) {
  const fs::path dir(out_dir);
  std::vector<std::string> top;
  for (const auto& f : files_in(dir, "")) {
    if (f == "summary.json")
      top.insert(top.begin(), "summary.json (every result, full precision)");
    else if (f != "plots.log" && !ends_with(f, ".tmp"))
      top.push_back(f);
  }
  constexpr std::size_t kWidth = 94;  // the lines are printed indented by 2
  std::vector<std::string> lines;
  auto add = [&](const std::string& prefix, const std::vector<std::string>& names,
                 const std::string& suffix) {
    if (names.empty()) return;
    const auto l = listing(prefix, names, 12, suffix, kWidth);
    lines.insert(lines.end(), l.begin(), l.end());
  };
  add("", top, "");
  add("fields/", files_in(dir / "fields", ".pvd"), " (ParaView)");
  add("plots/", files_in(dir / "plots", ".png"), "");
  return lines;
}

std::string run_table(const RunInfo& run, const scenario::Result& result) {
  std::string s = run.kind + (run.title.empty() ? "" : " \"" + run.title + "\"") + "\n";
  if (!run.scenario_file.empty()) s += "  scenario   " + run.scenario_file + "\n";
  s += "  threads    " + std::to_string(run.threads) + ", wall time " + format_wall(run.wall_s) +
       "\n";
  const auto rows = result_rows(result);
  if (!rows.empty()) s += "results\n" + format_rows(rows, "  ");
  if (result.table.empty()) {
    const auto nested = nested_keys(result.headline);
    if (!nested.empty()) s += "  (in summary.json only: " + join(nested, ", ") + ")\n";
  }
  if (run.validation || !result.checks.empty()) {
    const std::string v = verdict(result);
    s += "validation: " + v;
    if (v == "FAIL") s += " (criteria and measured values: summary.json \"validation\")";
    s += "\n";
  }
  const auto outs = output_lines(run.out_dir);
  if (!outs.empty()) {
    s += "outputs in " + run.out_dir + (ends_with(run.out_dir, "/") ? "" : "/") + "\n";
    for (const auto& l : outs) s += "  " + l + "\n";
  }
  return s;
}

std::string validate_block(const RunInfo& run, const scenario::Result& result, bool passed,
                           const std::string& error) {
  std::string s =
      std::string(passed ? "PASS " : "FAIL ") + run.kind + "  (" + format_wall(run.wall_s) + ")\n";
  if (!error.empty()) return s + "  error: " + error + "\n";
  s += format_rows(result_rows(result), "    ");
  if (!passed) {
    const std::string v = verdict(result);
    if (v != "FAIL") s += "  failed: " + v.substr(6, v.size() - 7) + "\n";
  }
  return s;
}

}  // namespace flapsim::app
