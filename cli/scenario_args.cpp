#include "scenario_args.hpp"

#include "dvp/base/whole_file.hpp"
#include "dvp/reports/metrics.hpp"

namespace dvp::cli {

sim::Scenario load_scenario_with_weights(const std::string& scenario, const std::string& weights_file) {
  sim::Weights base = sim::default_weights();
  if (!weights_file.empty()) {
    base = sim::parse_weights(read_whole_file(weights_file, "weight file"), weights_file, base);
  }
  return sim::load_scenario(scenario, base);
}

std::string outcome_line(const sim::RunRecord& r) {
  return reports::outcome_line(r.scenario.name, reports::compute_metrics(r));
}

}  // namespace dvp::cli
