// Reading scenario files: TOML text -> validated Params, for one registered Kind.
//
// A scenario file names its kind at the top (`kind = "vortex-ring"`) and sets any of the kind's
// keys; every key it leaves out takes its documented default. Unknown keys, wrong types,
// out-of-range values, missing required keys and TOML syntax errors raise InputError naming
// "file:line" and the key. Overrides "key.path=value" (the CLI's --set) are TOML values checked
// by the same rules ("abc" may be written unquoted for string keys).
#pragma once

#include <string>
#include <vector>

#include "flapsim/scenario/kind.hpp"
#include "flapsim/scenario/schema.hpp"

namespace flapsim::scenario {

struct Scenario {
  const Kind* kind = nullptr;
  Params params;
};

/// Keys every kind has (title, ...), followed by the kind's own keys.
Schema full_schema(const Kind& kind);

/// Parses and validates a scenario file, then applies the overrides in order.
Scenario load_scenario(const std::string& file, const std::vector<std::string>& overrides = {});
/// Parses scenario text (`name` is used in messages as the file name).
Scenario parse_scenario(const std::string& text, const std::string& name,
                        const std::vector<std::string>& overrides = {});
/// The kind's defaults (every key must have one), then the overrides. Used by `validate`.
Scenario default_scenario(const Kind& kind, const std::vector<std::string>& overrides = {});

/// Applies one "key.path=value" override to params (validated against schema).
void apply_override(const Schema& schema, Params& params, const std::string& assignment);

/// The fully resolved scenario as TOML (every key, with unit and description as comments):
/// parsing it back gives the same Params.
std::string resolved_toml(const Kind& kind, const Params& params);
/// s as a TOML basic string, quotes included (quotes, backslashes and control characters
/// escaped); bytes that are not UTF-8 are left as they are (a TOML reader refuses them).
std::string toml_string(const std::string& s);
/// A commented template listing every key of the kind with its default, range and unit.
std::string describe_kind(const Kind& kind);

}  // namespace flapsim::scenario
