// Weight files (scenarios/weights.toml, `--weights FILE`) and a scenario's [weights] and
// [planner] tables: every key known, every value inside its range
// (parameter_registry.hpp).
#include <toml++/toml.h>

#include <string>

#include "dvp/base/error.hpp"
#include "dvp/record/parameter_registry.hpp"
#include "dvp/record/scenario.hpp"
#include "toml_util.hpp"

namespace dvp::record {
namespace detail {
std::string_view default_weights_text();  // generated from scenarios/weights.toml
}

namespace {

void apply_weight(std::string_view key, const toml::node& node, const std::string& where,
                  Weights& w) {
  bool known = false;
  for_each_weight(w, [&](std::string_view name, double& value) {
    if (name != key) return;
    known = true;
    value =
        detail::require_in(node, where, std::string(name), find_parameter(name, false)->range, "");
  });
  if (!known) detail::fail_at(where, node, fmt::format("unknown weight '{}'", key));
}

}  // namespace

Weights apply_weights_table(const toml::table& table, const std::string& where, Weights w) {
  for (const auto& [key, node] : table) apply_weight(key.str(), node, where, w);
  return w;
}

PlannerSettings apply_planner_table(const toml::table& table, const std::string& where,
                                    PlannerSettings p) {
  // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
  for (const auto& entry : table) {
    const std::string_view key = entry.first.str();
    const toml::node& node = entry.second;
    bool known = false;
    for_each_planner_setting(p, [&](std::string_view name, auto& value) {
      if (name != key) return;
      known = true;
      const auto range = find_parameter(name, true)->range;
      if constexpr (std::is_same_v<std::remove_reference_t<decltype(value)>, int>) {
        value = detail::require_int_in(node, where, std::string(name), range);
      } else {
        value = detail::require_in(node, where, std::string(name), range, "");
      }
    });
    if (!known) detail::fail_at(where, node, fmt::format("unknown [planner] setting '{}'", key));
  }
  return p;
}

namespace {

// The flat weight keys plus a [planner] table.
Parameters apply_parameters(const toml::table& root, const std::string& where, Parameters p) {
  for (const auto& [key, node] : root) {
    if (key.str() == "planner") {
      p.planner =
          apply_planner_table(detail::require_table(node, where, "planner"), where, p.planner);
    } else {
      apply_weight(key.str(), node, where, p.weights);
    }
  }
  return p;
}

}  // namespace

Parameters parse_parameters(const std::string& toml_text, const std::string& where,
                            const Parameters& base) {
  const toml::table root = parse_toml(toml_text, where);
  // An empty file (or one of comments only) was once silently the defaults.
  if (root.empty())
    throw InputError(where,
                     "the weight file sets no weight (expected lines like 'overlap_hdv = 80.0')");
  return apply_parameters(root, where, base);
}

namespace {
// Parsed once, over all-zero values: every key must be in the shipped file.
const Parameters& built_in() {
  static const Parameters p = [] {
    const std::string where = "scenarios/weights.toml (built in)";
    const toml::table root = parse_toml(std::string(detail::default_weights_text()), where);
    Parameters zero{Weights{}, PlannerSettings{}};
    return apply_parameters(root, where, zero);
  }();
  return p;
}
}  // namespace

Weights default_weights() { return built_in().weights; }
PlannerSettings default_planner() { return built_in().planner; }

}  // namespace dvp::record
