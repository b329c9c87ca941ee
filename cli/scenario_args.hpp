#pragma once
// Shared by the subcommands that take scenarios.
#include <string>

#include <CLI/CLI.hpp>
#include <vector>

#include "dvp/pipeline/tree.hpp"
#include "dvp/sim/record.hpp"
#include "dvp/sim/scenario.hpp"

namespace dvp::cli {

// Loads `scenario` over the built-in weights, or over `weights_file` when not empty,
// refusing runs above `max_work` (sim/limits.hpp).
sim::Scenario load_scenario_with_weights(const std::string& scenario, const std::string& weights_file,
                                         double max_work);

// The checkout whose scenarios/ and golden/manifest.toml the command uses by default
// (pipeline/tree.hpp), found once per process.
pipeline::Tree tree_in_use();
// After a command that used it: its line ("tree /path (found from the current folder)")
// on stdout, last, so the user sees which scenarios and baselines were used.
void print_tree_used();

// `--max-work N`: the work budget of limits.hpp, for the commands that run scenarios.
void add_max_work_option(CLI::App& cmd, double& max_work);

// The one-line outcome printed per use-case (reports::outcome_line of its metrics).
std::string outcome_line(const sim::RunRecord& record);

}  // namespace dvp::cli
