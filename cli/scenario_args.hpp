#pragma once
// Shared by the subcommands that take scenarios.
#include <string>

#include <CLI/CLI.hpp>
#include <vector>

#include "dvp/sim/record.hpp"
#include "dvp/sim/scenario.hpp"

namespace dvp::cli {

// Loads `scenario` over the built-in weights, or over `weights_file` when not empty,
// refusing runs above `max_work` (sim/limits.hpp).
sim::Scenario load_scenario_with_weights(const std::string& scenario, const std::string& weights_file,
                                         double max_work);

// `--max-work N`: the work budget of limits.hpp, for the commands that run scenarios.
void add_max_work_option(CLI::App& cmd, double& max_work);

// The one-line outcome printed per use-case (reports::outcome_line of its metrics).
std::string outcome_line(const sim::RunRecord& record);

}  // namespace dvp::cli
