// Scenario schema and resolved parameters.
//
// Every scenario kind declares its keys once, in a Schema: the dotted key path ("vpm.h"), the
// type, the default (absent for a required key), the allowed range or choices, the unit and a
// one-line description. Parsing a TOML file against the schema rejects unknown keys, wrong types
// and out-of-range values with an InputError naming file:line and the key; `--set` overrides go
// through the same checks. The result is a Params: every key of the schema with its value, so a
// run can be written back out in full (scenario.resolved.toml) and repeated exactly.
//
// Units: values are stored as the file gives them (degrees stay degrees); each key's unit is in
// its schema entry, and the kind converts to SI once when it builds its models.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace flapsim::scenario {

enum class Type { Bool, Int, Double, String, IntArray, DoubleArray, TableArray };

/// The value of one field of a table in an array of tables.
using Scalar = std::variant<bool, std::int64_t, double, std::string>;
/// One table of an array of tables (TOML `[[a.b]]`): field name -> value, every field of the
/// key's `fields` present (defaults filled in).
using Record = std::map<std::string, Scalar>;

using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<std::int64_t>,
                           std::vector<double>, std::vector<Record>>;

/// v as a table field's value (std::logic_error for an array).
Scalar to_scalar(const Value& v);

/// One key of a schema.
struct Key {
  std::string path;  ///< dotted path, e.g. "vpm.h"
  Type type = Type::Double;
  std::optional<Value> def;          ///< default; empty = required
  double min = -1e300, max = 1e300;  ///< inclusive range for numbers (each element of arrays)
  bool min_exclusive = false;        ///< range is (min, max] instead of [min, max]
  std::vector<std::string> choices;  ///< allowed strings (empty = any)
  int array_size = -1;               ///< required array length (-1 = any non-empty)
  std::string unit;                  ///< "m", "m/s", "deg", "" for dimensionless
  std::string doc;                   ///< one line, shown in docs and the resolved file
  /// TableArray: the keys of each table (path = the field's name; Bool, Int, Double or String;
  /// a Double field with choices takes a number in range or one of those strings). The array
  /// must hold at least one table.
  std::vector<Key> fields;
};

/// The keys of one scenario kind. Builder-style: schema.real("vpm.h", 0.02, {0, 1}, "m", "...").
class Schema {
 public:
  struct Range {
    double min = -1e300, max = 1e300;
    bool min_exclusive = false;
  };
  /// positive(): (0, +inf); nonneg(): [0, +inf)
  static Range positive() { return {0.0, 1e300, true}; }
  static Range nonneg() { return {0.0, 1e300, false}; }

  Schema& real(const std::string& path, std::optional<double> def, Range r, const std::string& unit,
               const std::string& doc);
  Schema& integer(const std::string& path, std::optional<std::int64_t> def, Range r,
                  const std::string& doc);
  Schema& boolean(const std::string& path, std::optional<bool> def, const std::string& doc);
  Schema& string(const std::string& path, std::optional<std::string> def,
                 std::vector<std::string> choices, const std::string& doc);
  Schema& reals(const std::string& path, std::optional<std::vector<double>> def, int size, Range r,
                const std::string& unit, const std::string& doc);
  Schema& integers(const std::string& path, std::optional<std::vector<std::int64_t>> def, int size,
                   Range r, const std::string& doc);
  /// An array of tables (TOML `[[path]]`, or `path = [{...}, ...]`) whose tables have the keys
  /// `fields` (built with a Schema: its keys' paths are the field names); def: the tables'
  /// given fields (the others take their defaults).
  Schema& tables(const std::string& path, const Schema& fields,
                 std::optional<std::vector<Record>> def, const std::string& doc);

  /// Adds a fully specified key (throws std::logic_error if the path is already declared).
  Schema& add_key(Key k) { return add(std::move(k)); }

  /// A kind's own default for a key declared by a shared group (throws std::logic_error if the
  /// path is not declared or the value's type is not the key's).
  Schema& set_default(const std::string& path, Value def);

  const std::vector<Key>& keys() const { return keys_; }
  const Key* find(const std::string& path) const;

 private:
  Schema& add(Key k);
  std::vector<Key> keys_;
};

/// Resolved values for every key of a schema (defaults filled in).
class Params {
 public:
  double real(const std::string& path) const;
  std::int64_t integer(const std::string& path) const;
  bool boolean(const std::string& path) const;
  const std::string& string(const std::string& path) const;
  const std::vector<double>& reals(const std::string& path) const;
  const std::vector<std::int64_t>& integers(const std::string& path) const;
  const std::vector<Record>& tables(const std::string& path) const;

  /// "file:line" where the key was set, "--set" for an override, "default" otherwise. Use it
  /// in InputErrors a kind raises for cross-key checks (e.g. "domain too small for the ring").
  std::string where(const std::string& path) const;
  /// Name of the scenario file these came from ("" when built from defaults).
  const std::string& file() const { return file_; }

  // Used by the parser.
  void set(const std::string& path, Value v, std::string where);
  void set_file(std::string f) { file_ = std::move(f); }
  const std::map<std::string, Value>& values() const { return values_; }

 private:
  const Value& get(const std::string& path) const;
  std::map<std::string, Value> values_;
  std::map<std::string, std::string> where_;
  std::string file_;
};

}  // namespace flapsim::scenario
