// Writing a scenario back out as TOML: the resolved file of a run, and the kind templates.
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "flapsim/scenario/parse.hpp"

namespace flapsim::scenario {

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {  // TOML forbids them raw
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(c) & 0xffu);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

namespace {

/// Shortest text that reads back to the same double, always a TOML float.
std::string toml_real(double x) {
  char buf[40];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

Value as_value(const Scalar& x) {
  return std::visit([](const auto& y) -> Value { return y; }, x);
}

std::string toml_value(const Value& v) {
  struct V {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return toml_real(d); }
    std::string operator()(const std::string& s) const { return toml_string(s); }
    std::string operator()(const std::vector<std::int64_t>& a) const {
      std::string o = "[";
      for (std::size_t i = 0; i < a.size(); ++i) o += (i ? ", " : "") + std::to_string(a[i]);
      return o + "]";
    }
    std::string operator()(const std::vector<double>& a) const {
      std::string o = "[";
      for (std::size_t i = 0; i < a.size(); ++i) o += (i ? ", " : "") + toml_real(a[i]);
      return o + "]";
    }
    std::string operator()(const std::vector<Record>& a) const {  // inline tables
      std::string o = "[";
      for (std::size_t i = 0; i < a.size(); ++i) {
        o += i ? ", {" : "{";
        bool first = true;
        for (const auto& [name, x] : a[i]) {
          o += (first ? "" : ", ") + name + " = " + std::visit(*this, as_value(x));
          first = false;
        }
        o += "}";
      }
      return o + "]";
    }
  };
  return std::visit(V{}, v);
}

std::string comment(const Key& k) {
  std::string c = "  # ";
  if (!k.unit.empty()) c += "[" + k.unit + "] ";
  c += k.doc;
  return c;
}

std::string range_doc(const Key& k) {
  std::ostringstream os;
  const bool has_min = k.min > -1e299, has_max = k.max < 1e299;
  if (!k.choices.empty()) {
    if (k.type == Type::Double)  // a number or a word
      os << "range [" << (has_min ? toml_real(k.min) : "-inf") << ", "
         << (has_max ? toml_real(k.max) : "inf") << "] or";
    else
      os << "one of";
    for (const auto& c : k.choices) os << " \"" << c << "\"";
  } else if (has_min || has_max) {
    os << "range " << (k.min_exclusive ? "(" : "[") << (has_min ? toml_real(k.min) : "-inf") << ", "
       << (has_max ? toml_real(k.max) : "inf") << "]";
  }
  return os.str();
}

/// Groups keys by table ("a.b.c" -> table "a.b", key "c"), in schema order.
template <class F>
void by_table(const Schema& schema, F&& emit) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Key*>> groups;
  for (const Key& k : schema.keys()) {
    const auto dot = k.path.rfind('.');
    const std::string table = dot == std::string::npos ? "" : k.path.substr(0, dot);
    if (!groups.count(table)) order.push_back(table);
    groups[table].push_back(&k);
  }
  // Top-level keys first (TOML requires them before any [table]).
  std::stable_partition(order.begin(), order.end(), [](const std::string& t) { return t.empty(); });
  for (const auto& t : order) emit(t, groups[t]);
}

std::string leaf(const Key& k) {
  const auto dot = k.path.rfind('.');
  return dot == std::string::npos ? k.path : k.path.substr(dot + 1);
}

/// The [[table.leaf]] blocks of an array-of-tables key k (after its table's other keys):
/// every field of every table, commented with its unit and doc (and range when `ranges`).
void emit_tables(std::ostringstream& os, const Key& k, const std::vector<Record>& tables,
                 bool ranges) {
  for (const Record& r : tables) {
    os << "\n[[" << k.path << "]]  # " << k.doc << "\n";
    for (const Key& f : k.fields) {
      auto it = r.find(f.path);
      if (it == r.end()) continue;
      os << f.path << " = " << toml_value(as_value(it->second)) << comment(f);
      const std::string rd = ranges ? range_doc(f) : "";
      if (!rd.empty()) os << "; " << rd;
      os << "\n";
    }
  }
}

}  // namespace

std::string resolved_toml(const Kind& kind, const Params& params) {
  std::ostringstream os;
  os << "# flapsim resolved scenario: every key with the value used (defaults filled in).\n"
     << "# Repeat the run exactly with: flapsim run scenario.resolved.toml\n";
  if (!params.file().empty()) os << "# from: " << params.file() << "\n";
  os << "kind = " << toml_string(kind.name) << "\n";
  by_table(full_schema(kind), [&](const std::string& table, const std::vector<const Key*>& keys) {
    if (!table.empty()) os << "\n[" << table << "]\n";
    for (const Key* k : keys) {
      auto it = params.values().find(k->path);
      if (it == params.values().end() || k->type == Type::TableArray) continue;
      os << leaf(*k) << " = " << toml_value(it->second) << comment(*k) << "\n";
    }
    for (const Key* k : keys) {  // TOML: a table's [[arrays]] after its other keys
      auto it = params.values().find(k->path);
      if (it != params.values().end() && k->type == Type::TableArray)
        emit_tables(os, *k, std::get<std::vector<Record>>(it->second), false);
    }
  });
  return os.str();
}

std::string describe_kind(const Kind& kind) {
  std::ostringstream os;
  os << "# kind \"" << kind.name << "\": " << kind.summary << "\n"
     << "# Every key with its default; a key without a default is required (shown commented).\n"
     << "kind = " << toml_string(kind.name) << "\n";
  by_table(full_schema(kind), [&](const std::string& table, const std::vector<const Key*>& keys) {
    if (!table.empty()) os << "\n[" << table << "]\n";
    for (const Key* k : keys) {
      if (k->type == Type::TableArray) continue;
      std::string r = range_doc(*k);
      if (k->def)
        os << leaf(*k) << " = " << toml_value(*k->def) << comment(*k);
      else
        os << "# " << leaf(*k) << " = ...   (required)" << comment(*k);
      if (!r.empty()) os << "; " << r;
      os << "\n";
    }
    for (const Key* k : keys)
      if (k->type == Type::TableArray && k->def)
        emit_tables(os, *k, std::get<std::vector<Record>>(*k->def), true);
  });
  return os.str();
}

}  // namespace flapsim::scenario
