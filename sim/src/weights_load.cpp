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
  for (const auto& [key, node] : table) {
    bool known = false;
    for_each_weight(w, [&](std::string_view name, double& value) {
      if (name != key.str()) return;
      known = true;
      const auto range = limits::weight_range(name);
      value = detail::require_in(node, where, std::string(name), range, "");
    });
    if (!known) detail::fail_at(where, node, fmt::format("unknown weight '{}'", key.str()));
  }
  return w;
}

namespace limits {
Range weight_range(std::string_view key) {
  // Distances (m): the epsilon floors 1/d^2 (III.A), so it must stay above zero.
  if (key == "overlap_epsilon_m") return {1e-3, 100.0};
  if (key == "overlap_max_distance_m" || key == "overlap_max_lateral_m" || key == "collision_tolerance_m")
    return {0.0, 1000.0};
  // III.I constraint limits, in their own units.
  if (key == "max_forward_accel" || key == "max_braking_decel") return {0.0, 50.0};  // m/s^2
  if (key == "min_speed") return kSpeedMps;                                         // m/s
  if (key == "max_yaw_rate") return {0.0, 20.0};                                    // rad/s
  return kWeight;
}
}  // namespace limits

Weights parse_weights(const std::string& toml_text, const std::string& where, Weights base) {
  return apply_weights_table(parse_toml(toml_text, where), where, base);
}

Weights default_weights() {
  static const Weights w = parse_weights(std::string(detail::default_weights_text()),
                                         "scenarios/weights.toml (built in)", Weights{});
  return w;
}

}  // namespace dvp::sim
