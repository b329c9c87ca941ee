// Weights from TOML (scenarios/weights.toml and a scenario's [weights] table).
#include <toml++/toml.h>

#include <string>

#include "dvp/base/error.hpp"
#include "dvp/sim/scenario.hpp"
#include "toml_util.hpp"

namespace dvp::sim {
namespace detail {
std::string_view default_weights_text();  // generated from scenarios/weights.toml
}

Weights apply_weights_table(const toml::table& table, const std::string& where, Weights w) {
  // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
  for (const auto& entry : table) {
    const auto& key = entry.first;
    const auto& node = entry.second;
    bool known = false;
    for_each_weight(w, [&](std::string_view name, double& value) {
      if (name != key.str()) return;
      known = true;
      value = detail::require_number(node, where, std::string(name));
    });
    if (!known) detail::fail_at(where, node, fmt::format("unknown weight '{}'", key.str()));
  }
  return w;
}

Weights parse_weights(const std::string& toml_text, const std::string& where, Weights base) {
  return apply_weights_table(parse_toml(toml_text, where), where, base);
}

Weights default_weights() {
  static const Weights w = parse_weights(std::string(detail::default_weights_text()),
                                         "scenarios/weights.toml (built in)", Weights{});
  return w;
}

}  // namespace dvp::sim
