#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "flapsim/scenario/kind.hpp"

namespace flapsim::scenario {

namespace {
// Function-local static: registrations from other translation units may run before any global
// of this file is initialised.
std::map<std::string, Kind>& table() {
  static std::map<std::string, Kind> t;
  return t;
}
}  // namespace

bool register_kind(Kind kind) {
  auto& t = table();
  if (kind.name.empty() || !kind.run || t.count(kind.name)) {
    std::fprintf(stderr, "flapsim: internal error: bad or duplicate scenario kind '%s'\n",
                 kind.name.c_str());
    std::abort();
  }
  std::string name = kind.name;
  t.emplace(name, std::move(kind));
  return true;
}

std::vector<const Kind*> kinds() {
  std::vector<const Kind*> out;
  for (const auto& [name, k] : table()) out.push_back(&k);
  return out;
}

const Kind* find_kind(const std::string& name) {
  auto it = table().find(name);
  return it == table().end() ? nullptr : &it->second;
}

}  // namespace flapsim::scenario
