#include "scenario_args.hpp"

#include <fmt/format.h>

#include <optional>

#include "dvp/base/whole_file.hpp"
#include "dvp/reports/metrics.hpp"
#include "option_checks.hpp"

namespace dvp::cli {

sim::Scenario load_scenario_with_weights(const std::string& scenario, const std::string& weights_file,
                                         double max_work) {
  sim::Parameters base;
  if (!weights_file.empty()) base = sim::parse_parameters(read_whole_file(weights_file, "weight file"), weights_file, base);
  return sim::load_scenario(scenario, base, max_work);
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

void add_max_work_option(CLI::App& cmd, double& max_work) {
  cmd.add_option("--max-work", max_work,
                 "Refuse runs needing more than this many units of work (steps x MEVs x vehicles x prediction "
                 "points; README \"Bad input\")")
      ->check(finite_number(1.0, 1e15))
      ->capture_default_str();
}

std::string outcome_line(const sim::RunRecord& r) {
  return reports::outcome_line(r.scenario.name, reports::compute_metrics(r));
}

}  // namespace dvp::cli
