#pragma once
// Shared by the subcommands that take scenarios.
#include <string>
#include <vector>

#include "dvp/sim/record.hpp"
#include "dvp/sim/scenario.hpp"

namespace dvp::cli {

// Loads `scenario` over the built-in weights, or over `weights_file` when not empty.
sim::Scenario load_scenario_with_weights(const std::string& scenario, const std::string& weights_file);

// "fig1_two_mevs: collisions 0, speed kept M1 93% M2 100%, lane changes 1, score 4.1"
std::string outcome_line(const sim::RunRecord& record);

}  // namespace dvp::cli

namespace dvp::cli {
// The built-in suite: every scenarios/*.toml of the source tree except weights.toml,
// sorted by name.
std::vector<std::string> builtin_suite();
}  // namespace dvp::cli
