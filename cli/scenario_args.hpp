#pragma once
// Shared by the subcommands that take scenarios.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "dvp/pipeline/tree.hpp"
#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::cli {

// What every command that runs scenarios takes: `--weights FILE` (the base weights and
// [planner]), `--max-work N` (limits.hpp) and `--set PATH=VALUE` (repeatable).
struct ScenarioArgs {
  std::string weights;
  double max_work = record::limits::kDefaultMaxWork;
  std::vector<std::string> overrides;
  record::LoadOptions load_options() const;  // reads the weight file
};
void add_scenario_options(CLI::App& cmd, ScenarioArgs& args);

// The checkout whose scenarios/ and golden/manifest.toml the command uses by default
// (pipeline/tree.hpp), found once per process.
pipeline::Tree tree_in_use();
// After a command that used it: its line ("tree /path (found from the current folder)")
// on stdout, last, so the user sees which scenarios and baselines were used.
void print_tree_used();

// The one-line outcome printed per use-case (reports::outcome_line of its metrics).
std::string outcome_line(const record::RunRecord& record);

}  // namespace dvp::cli
