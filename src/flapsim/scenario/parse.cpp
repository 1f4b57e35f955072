#include "flapsim/scenario/parse.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include <toml++/toml.h>

#include "flapsim/core/error.hpp"

namespace flapsim::scenario {

namespace {

std::string type_name(const Key& k) {
  switch (k.type) {
    case Type::Bool:
      return "a boolean (true/false)";
    case Type::Int:
      return "an integer";
    case Type::Double:
      return "a number";
    case Type::String:
      return "a string";
    case Type::IntArray:
      return k.array_size > 0 ? "an array of " + std::to_string(k.array_size) + " integers"
                              : "an array of integers";
    case Type::DoubleArray:
      return k.array_size > 0 ? "an array of " + std::to_string(k.array_size) + " numbers"
                              : "an array of numbers";
    case Type::TableArray:
      return "an array of tables ([[" + k.path + "]] or [{...}, ...])";
  }
  return "?";
}

std::string node_desc(const toml::node& n) {
  std::ostringstream os;
  if (n.is_table()) return "a table";
  if (n.is_array()) return "an array";
  if (n.is_string()) {
    os << "the string \"" << *n.value<std::string>() << "\"";
    return os.str();
  }
  if (n.is_integer())
    os << *n.value<std::int64_t>();
  else if (n.is_floating_point())
    os << *n.value<double>();
  else if (n.is_boolean())
    os << (*n.value<bool>() ? "true" : "false");
  else
    os << "a date/time";
  return os.str();
}

std::string fmt_num(double x) {
  std::ostringstream os;
  os.precision(12);
  os << x;
  return os.str();
}

std::string range_text(const Key& k) {
  const bool has_min = k.min > -1e299, has_max = k.max < 1e299;
  std::string u = k.unit.empty() ? "" : " " + k.unit;
  if (has_min && has_max)
    return std::string("in ") + (k.min_exclusive ? "(" : "[") + fmt_num(k.min) + ", " +
           fmt_num(k.max) + "]" + u;
  if (has_min) return std::string(k.min_exclusive ? "> " : ">= ") + fmt_num(k.min) + u;
  if (has_max) return "<= " + fmt_num(k.max) + u;
  return "any";
}

void check_range(const Key& k, double x, const std::string& where) {
  const bool low = k.min_exclusive ? !(x > k.min) : !(x >= k.min);
  if (!std::isfinite(x) || low || x > k.max)
    throw InputError(where, "key '" + k.path + "' = " + fmt_num(x) + " is out of range: must be " +
                                range_text(k));
}

/// Levenshtein distance, for "did you mean" hints.
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// The schema key a mistyped path most likely meant: one that differs only in letter case, else
/// the nearest by edit distance ignoring case (ties: the nearest with case), within 3 edits.
std::string nearest_key(const Schema& schema, const std::string& path) {
  const std::string p = lower(path);
  std::string best;
  std::pair<std::size_t, std::size_t> best_d{4, 0};  // (distance ignoring case, with case)
  for (const Key& k : schema.keys()) {
    const std::pair<std::size_t, std::size_t> dk{distance(p, lower(k.path)),
                                                 distance(path, k.path)};
    if (dk < best_d) best_d = dk, best = k.path;
  }
  return best;
}

std::string unknown_key_message(const Schema& schema, const std::string& path) {
  const std::string best = nearest_key(schema, path);
  std::string msg = "unknown key '" + path + "'";
  if (!best.empty())
    msg += " (did you mean '" + best + "'?)";
  else
    msg += " (`flapsim describe KIND` lists the keys)";
  return msg;
}

/// Converts a TOML leaf to the key's type, checking type and range.
Value to_value(const Key& k, const toml::node& n, const std::string& where) {
  auto wrong = [&]() {
    return InputError(where,
                      "key '" + k.path + "' must be " + type_name(k) + ", got " + node_desc(n));
  };
  auto number = [&](const toml::node& e) -> double {
    if (e.is_integer()) return static_cast<double>(*e.value<std::int64_t>());
    if (e.is_floating_point()) return *e.value<double>();
    throw wrong();
  };
  switch (k.type) {
    case Type::Bool:
      if (!n.is_boolean()) throw wrong();
      return *n.value<bool>();
    case Type::Int: {
      if (!n.is_integer()) throw wrong();
      auto v = *n.value<std::int64_t>();
      check_range(k, static_cast<double>(v), where);
      return v;
    }
    case Type::Double: {
      if (n.is_string() && !k.choices.empty()) {  // a number, or one of these words
        const std::string w = *n.value<std::string>();
        if (std::find(k.choices.begin(), k.choices.end(), w) != k.choices.end()) return w;
        std::string list;
        for (const auto& c : k.choices) list += ", \"" + c + "\"";
        throw InputError(where, "key '" + k.path + "' = \"" + w + "\" must be a number or one of " +
                                    list.substr(2));
      }
      double v = number(n);
      check_range(k, v, where);
      return v;
    }
    case Type::String: {
      if (!n.is_string()) throw wrong();
      std::string s = *n.value<std::string>();
      if (!k.choices.empty() &&
          std::find(k.choices.begin(), k.choices.end(), s) == k.choices.end()) {
        std::string list;
        for (const auto& c : k.choices) list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
        throw InputError(where, "key '" + k.path + "' = \"" + s + "\" is not one of " + list);
      }
      return s;
    }
    case Type::IntArray:
    case Type::DoubleArray: {
      const toml::array* a = n.as_array();
      if (!a || a->empty()) throw wrong();
      if (k.array_size > 0 && static_cast<int>(a->size()) != k.array_size) throw wrong();
      if (k.type == Type::IntArray) {
        std::vector<std::int64_t> v;
        for (const auto& e : *a) {
          if (!e.is_integer()) throw wrong();
          v.push_back(*e.value<std::int64_t>());
          check_range(k, static_cast<double>(v.back()), where);
        }
        return v;
      }
      std::vector<double> v;
      for (const auto& e : *a) {
        v.push_back(number(e));
        check_range(k, v.back(), where);
      }
      return v;
    }
    case Type::TableArray:
      break;  // to_tables
  }
  throw wrong();
}

std::string at(const std::string& name, const toml::node& n) {
  const auto& src = n.source();
  if (src.begin.line == 0) return name;
  return name + ":" + std::to_string(src.begin.line);
}

bool is_table_prefix(const Schema& schema, const std::string& path) {
  const std::string pre = path + ".";
  for (const Key& k : schema.keys())
    if (k.path.compare(0, pre.size(), pre) == 0) return true;
  return false;
}

std::string field_message(const Key& k, const std::string& name, std::size_t i) {
  std::string list;
  for (const Key& f : k.fields) list += (list.empty() ? "" : ", ") + f.path;
  return "unknown key '" + name + "' in table " + std::to_string(i + 1) + " of [[" + k.path +
         "]] (its keys: " + list + ")";
}

/// An array of tables against the key's fields: unknown fields, wrong types and ranges are
/// InputErrors naming the table's line (file: the source name; lines: whether node's source
/// lines are the file's) and "path[i].field"; missing fields take their defaults.
Value to_tables(const Key& k, const toml::node& n, const std::string& file, bool lines) {
  const std::string where = lines ? at(file, n) : file;
  const toml::array* a = n.as_array();
  if (!a || a->empty())
    throw InputError(where,
                     "key '" + k.path + "' must be " + type_name(k) + ", got " + node_desc(n));
  std::vector<Record> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const std::string ew = lines ? at(file, e) : file;
    const toml::table* t = e.as_table();
    if (!t)
      throw InputError(ew, "key '" + k.path + "' must be " + type_name(k) + ", element " +
                               std::to_string(i + 1) + " is " + node_desc(e));
    Record r;
    for (const auto& [key, node] : *t) {
      const std::string name(key.str());
      const Key* f = nullptr;
      for (const Key& c : k.fields)
        if (c.path == name) f = &c;
      const std::string fw = lines ? at(file, node) : file;
      if (!f) throw InputError(fw, field_message(k, name, i));
      Key full = *f;
      full.path = k.path + "[" + std::to_string(i + 1) + "]." + name;
      r[name] = to_scalar(to_value(full, node, fw));
    }
    for (const Key& f : k.fields)
      if (!r.count(f.path)) {
        if (!f.def)
          throw InputError(ew, "missing required key '" + f.path + "' in table " +
                                   std::to_string(i + 1) + " of [[" + k.path + "]] (" + f.doc +
                                   ")");
        r[f.path] = to_scalar(*f.def);
      }
    out.push_back(std::move(r));
  }
  return out;
}

void walk(const Schema& schema, const toml::table& t, const std::string& prefix,
          const std::string& name, Params& params) {
  for (const auto& [key, node] : t) {
    const std::string path =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (prefix.empty() && path == "kind") continue;
    const std::string where = at(name, node);
    if (const Key* k = schema.find(path)) {
      params.set(
          path,
          k->type == Type::TableArray ? to_tables(*k, node, name, true) : to_value(*k, node, where),
          where);
    } else if (node.is_table() && is_table_prefix(schema, path)) {
      walk(schema, *node.as_table(), path, name, params);
    } else if (node.is_table()) {
      throw InputError(where, "unknown table [" + path + "] " +
                                  unknown_key_message(schema, path).substr(13 + path.size()));
    } else {
      throw InputError(where, unknown_key_message(schema, path));
    }
  }
}

void fill_defaults(const Schema& schema, Params& params, const std::string& name) {
  for (const Key& k : schema.keys()) {
    if (params.values().count(k.path)) continue;
    if (!k.def) throw InputError(name, "missing required key '" + k.path + "' (" + k.doc + ")");
    params.set(k.path, *k.def, "default");
  }
}

Scenario from_table(const toml::table& tbl, const std::string& name,
                    const std::vector<std::string>& overrides) {
  const toml::node* kn = tbl.get("kind");
  if (!kn) throw InputError(name, "missing required key 'kind' (the scenario kind to run)");
  if (!kn->is_string())
    throw InputError(at(name, *kn), "key 'kind' must be a string, got " + node_desc(*kn));
  const std::string kind_name = *kn->value<std::string>();
  const Kind* kind = find_kind(kind_name);
  if (!kind) {
    std::string list;
    for (const Kind* k : kinds()) list += (list.empty() ? "" : ", ") + k->name;
    throw InputError(at(name, *kn),
                     "unknown scenario kind '" + kind_name + "' (known: " + list + ")");
  }
  Scenario sc;
  sc.kind = kind;
  sc.params.set_file(name);
  const Schema schema = full_schema(*kind);
  walk(schema, tbl, "", name, sc.params);
  for (const auto& o : overrides) apply_override(schema, sc.params, o);
  fill_defaults(schema, sc.params, name);
  return sc;
}

}  // namespace

Schema full_schema(const Kind& kind) {
  Schema s;
  s.string("title", std::string(), {}, "free text describing the run, copied to summary.json");
  for (const Key& k : kind.schema.keys()) s.add_key(k);
  return s;
}

void apply_override(const Schema& schema, Params& params, const std::string& assignment) {
  const std::string where = "--set " + assignment;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(where, "expected key.path=value");
  std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  path.erase(0, path.find_first_not_of(" \t"));
  path.erase(path.find_last_not_of(" \t") + 1);
  const Key* k = schema.find(path);
  if (!k) throw InputError(where, unknown_key_message(schema, path));
  toml::table t;
  try {
    t = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    if (k->type != Type::String)
      throw InputError(where,
                       "key '" + path + "' must be " + type_name(*k) + ", got '" + value + "'");
    try {  // an unquoted string: read as the TOML string it stands for (UTF-8 checked)
      t = toml::parse("v = " + toml_string(value));
    } catch (const toml::parse_error& e) {
      throw InputError(where, "key '" + path + "': the value is not valid text (" +
                                  std::string(e.description()) + ")");
    }
  }
  const toml::node* n = t.get("v");
  params.set(
      path, k->type == Type::TableArray ? to_tables(*k, *n, where, false) : to_value(*k, *n, where),
      where);
}

Scenario parse_scenario(const std::string& text, const std::string& name,
                        const std::vector<std::string>& overrides) {
  toml::table tbl;
  try {
    tbl = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError(name + ":" + std::to_string(e.source().begin.line),
                     "TOML syntax error: " + std::string(e.description()));
  }
  return from_table(tbl, name, overrides);
}

Scenario load_scenario(const std::string& file, const std::vector<std::string>& overrides) {
  std::ifstream f(file);
  if (!f) throw InputError(file, "cannot open scenario file (does it exist?)");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_scenario(ss.str(), file, overrides);
}

Scenario default_scenario(const Kind& kind, const std::vector<std::string>& overrides) {
  Scenario sc;
  sc.kind = &kind;
  const Schema schema = full_schema(kind);
  for (const auto& o : overrides) apply_override(schema, sc.params, o);
  fill_defaults(schema, sc.params, "defaults of kind '" + kind.name + "'");
  return sc;
}

}  // namespace flapsim::scenario
