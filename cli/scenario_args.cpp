#include "scenario_args.hpp"

#include <fmt/format.h>

#include <optional>

#include "dvp/base/whole_file.hpp"
#include "dvp/reports/metrics.hpp"
#include "option_checks.hpp"

namespace dvp::cli {

record::LoadOptions ScenarioArgs::load_options() const {
  record::LoadOptions o;
  if (!weights.empty())
    o.base = record::parse_parameters(read_whole_file(weights, "weight file", kMaxTomlFileBytes),
                                      weights, o.base);
  o.max_work = max_work;
  o.overrides = overrides;
  return o;
}

void add_scenario_options(CLI::App& cmd, ScenarioArgs& args) {
  cmd.add_option("--weights", args.weights,
                 "Base weight file instead of the built-in scenarios/weights.toml");
  cmd.add_option("--max-work", args.max_work,
                 "Refuse runs needing more than this many units of work (steps x MEVs x vehicles x "
                 "prediction "
                 "points; docs/scenarios.md#limits)")
      ->check(finite_number(record::limits::kMaxWork.min, record::limits::kMaxWork.max))
      ->capture_default_str();
  cmd.add_option("--set", args.overrides,
                 "Override a scenario value, checked as the file is: PATH=VALUE, e.g. "
                 "weights.overlap_planned=500, "
                 "vehicles.M1.speed=12, vehicles.*.mode=non_cooperative, road.lanes=4, "
                 "duration_s=6 (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

namespace {
std::optional<pipeline::Tree>& used_tree() {
  static std::optional<pipeline::Tree> tree;
  return tree;
}
}  // namespace

pipeline::Tree tree_in_use() {
  auto& tree = used_tree();
  if (!tree) tree = pipeline::find_tree();
  return *tree;
}

void print_tree_used() {
  if (used_tree()) fmt::print("{}\n", pipeline::describe(*used_tree()));
}

std::string outcome_line(const record::RunRecord& r) {
  return reports::outcome_line(r.scenario.name, reports::compute_metrics(r));
}

}  // namespace dvp::cli
