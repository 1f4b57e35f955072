#include "flapsim/scenario/schema.hpp"

#include <stdexcept>

namespace flapsim::scenario {

Scalar to_scalar(const Value& v) {
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return *i;
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const std::string* s = std::get_if<std::string>(&v)) return *s;
  throw std::logic_error("schema: an array is not a table field's value");
}

Schema& Schema::add(Key k) {
  for (const Key& e : keys_)
    if (e.path == k.path) throw std::logic_error("schema: key declared twice: " + k.path);
  keys_.push_back(std::move(k));
  return *this;
}

Schema& Schema::set_default(const std::string& path, Value def) {
  for (Key& e : keys_)
    if (e.path == path) {
      if (!e.def || e.def->index() != def.index())
        throw std::logic_error("schema: set_default of another type: " + path);
      e.def = std::move(def);
      return *this;
    }
  throw std::logic_error("schema: set_default of an undeclared key: " + path);
}

Schema& Schema::real(const std::string& path, std::optional<double> def, Range r,
                     const std::string& unit, const std::string& doc) {
  Key k{path, Type::Double, std::nullopt, r.min, r.max, r.min_exclusive, {}, -1, unit, doc, {}};
  if (def) k.def = *def;
  return add(std::move(k));
}

Schema& Schema::integer(const std::string& path, std::optional<std::int64_t> def, Range r,
                        const std::string& doc) {
  Key k{path, Type::Int, std::nullopt, r.min, r.max, r.min_exclusive, {}, -1, "", doc, {}};
  if (def) k.def = *def;
  return add(std::move(k));
}

Schema& Schema::boolean(const std::string& path, std::optional<bool> def, const std::string& doc) {
  Key k{path, Type::Bool, std::nullopt, -1e300, 1e300, false, {}, -1, "", doc, {}};
  if (def) k.def = *def;
  return add(std::move(k));
}

Schema& Schema::string(const std::string& path, std::optional<std::string> def,
                       std::vector<std::string> choices, const std::string& doc) {
  Key k{path, Type::String, std::nullopt, -1e300, 1e300, false, std::move(choices),
        -1,   "",           doc,          {}};
  if (def) k.def = *def;
  return add(std::move(k));
}

Schema& Schema::reals(const std::string& path, std::optional<std::vector<double>> def, int size,
                      Range r, const std::string& unit, const std::string& doc) {
  Key k{path, Type::DoubleArray, std::nullopt, r.min, r.max, r.min_exclusive, {}, size, unit, doc,
        {}};
  if (def) k.def = *def;
  return add(std::move(k));
}

Schema& Schema::integers(const std::string& path, std::optional<std::vector<std::int64_t>> def,
                         int size, Range r, const std::string& doc) {
  Key k{path, Type::IntArray, std::nullopt, r.min, r.max, r.min_exclusive, {}, size, "", doc, {}};
  if (def) k.def = *def;
  return add(std::move(k));
}

Schema& Schema::tables(const std::string& path, const Schema& fields,
                       std::optional<std::vector<Record>> def, const std::string& doc) {
  Key k{path, Type::TableArray, std::nullopt, -1e300, 1e300, false, {}, -1, "", doc, {}};
  for (const Key& f : fields.keys()) {
    if (f.type == Type::IntArray || f.type == Type::DoubleArray || f.type == Type::TableArray)
      throw std::logic_error("schema: a table field must be a scalar: " + path + "." + f.path);
    k.fields.push_back(f);
  }
  if (def) {
    if (def->empty()) throw std::logic_error("schema: empty default array of tables: " + path);
    for (Record& r : *def) {
      for (const auto& [name, v] : r)
        if (!fields.find(name))
          throw std::logic_error("schema: default of an undeclared field: " + path + "." + name);
      for (const Key& f : k.fields)
        if (!r.count(f.path)) {
          if (!f.def) throw std::logic_error("schema: default without required field " + f.path);
          r[f.path] = to_scalar(*f.def);
        }
    }
    k.def = std::move(*def);
  }
  return add(std::move(k));
}

const Key* Schema::find(const std::string& path) const {
  for (const Key& k : keys_)
    if (k.path == path) return &k;
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// Params

const Value& Params::get(const std::string& path) const {
  auto it = values_.find(path);
  if (it == values_.end())
    throw std::logic_error("scenario parameter not in schema (program error): " + path);
  return it->second;
}

namespace {
template <class T>
const T& typed(const Value& v, const std::string& path, const char* want) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw std::logic_error("scenario parameter " + path + " is not " + want + " (program error)");
}
}  // namespace

double Params::real(const std::string& path) const {
  return typed<double>(get(path), path, "a real");
}
std::int64_t Params::integer(const std::string& path) const {
  return typed<std::int64_t>(get(path), path, "an integer");
}
bool Params::boolean(const std::string& path) const {
  return typed<bool>(get(path), path, "a boolean");
}
const std::string& Params::string(const std::string& path) const {
  return typed<std::string>(get(path), path, "a string");
}
const std::vector<double>& Params::reals(const std::string& path) const {
  return typed<std::vector<double>>(get(path), path, "an array of reals");
}
const std::vector<std::int64_t>& Params::integers(const std::string& path) const {
  return typed<std::vector<std::int64_t>>(get(path), path, "an array of integers");
}

const std::vector<Record>& Params::tables(const std::string& path) const {
  return typed<std::vector<Record>>(get(path), path, "an array of tables");
}

std::string Params::where(const std::string& path) const {
  auto it = where_.find(path);
  return it == where_.end() ? std::string("default") : it->second;
}

void Params::set(const std::string& path, Value v, std::string where) {
  values_[path] = std::move(v);
  where_[path] = std::move(where);
}

}  // namespace flapsim::scenario
