// `--set PATH=VALUE` (LoadOptions::overrides): each override is parsed as a small TOML
// document named after itself and moved into the scenario's table before validation, so
// a bad value fails exactly as it would in the file, and its error names the override
// (toml_util.hpp's fail_at reads the node's source name).
#include "overrides.hpp"

#include <sstream>

#include "toml_util.hpp"

namespace dvp::record {
namespace {

// Leaves replace, tables merge; nodes are moved so they keep their "--set ..." source.
void merge(toml::table& into, toml::table&& from) {
  for (auto&& [key, node] : from) {
    auto* from_table = node.as_table();
    auto* into_node = into.get(key.str());
    if (from_table != nullptr && into_node != nullptr && into_node->is_table()) {
      merge(*into_node->as_table(), std::move(*from_table));
    } else {
      into.insert_or_assign(key, std::move(node));
    }
  }
}

// "KEY = VALUE" as TOML; VALUE that is not a TOML value (a bare word) is taken as a string.
toml::table snippet(const std::string& key, const std::string& value, const std::string& label) {
  try {
    return toml::parse(key + " = " + value, label);
  } catch (const toml::parse_error&) {
  }
  std::ostringstream quoted;
  quoted << toml::value<std::string>(value);
  try {
    return toml::parse(key + " = " + quoted.str(), label);
  } catch (const toml::parse_error& e) {
    throw InputError(label, fmt::format("'{}' is not a key path ({})", key, e.description()));
  }
}

void apply_one(toml::table& root, const std::string& text) {
  const std::string label = "--set " + text;
  // A newline would let one --set carry a second assignment that the list of overrides
  // does not show; no key or value needs a control character.
  if (has_control_character(text)) throw InputError(label, "must not contain control characters");
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(label, "expected PATH=VALUE");
  const std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  // vehicles.ID.KEY (ID may be *): the vehicle tables whose id matches.
  if (path.starts_with("vehicles.")) {
    const auto dot = path.find('.', 9);
    if (dot == std::string::npos || dot == 9 || dot + 1 == path.size()) {
      throw InputError(label, "expected vehicles.ID.KEY=VALUE (ID a vehicle's id, or *)");
    }
    const std::string id = path.substr(9, dot - 9), key = path.substr(dot + 1);
    auto* vehicles = root.get_as<toml::array>("vehicles");
    int matched = 0;
    for (std::size_t i = 0; vehicles != nullptr && i < vehicles->size(); ++i) {
      auto* v = vehicles->get_as<toml::table>(i);
      if (v == nullptr) continue;
      const auto vid = (*v)["id"].value<std::string>();
      if (id != "*" && vid != id) continue;
      // `*` is every vehicle the key applies to: `mode` only MEVs have (IV.A).
      if (id == "*" && key == "mode" && (*v)["kind"].value<std::string>() != "mev") continue;
      merge(*v, snippet(key, value, label));
      ++matched;
    }
    if (matched == 0) throw InputError(label, fmt::format("no vehicle '{}' in the scenario", id));
    return;
  }
  merge(root, snippet(path, value, label));
}

}  // namespace

void apply_overrides(toml::table& root, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) apply_one(root, o);
}

}  // namespace dvp::record
