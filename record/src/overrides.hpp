#pragma once
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace dvp::record {

// Applies `--set PATH=VALUE`s to a scenario's parsed TOML, in order (LoadOptions).
// Throws InputError naming the override for a malformed one or an unknown vehicle id.
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides);

}  // namespace dvp::record
