#include "scenario_args.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "dvp/base/error.hpp"
#include "dvp/reports/metrics.hpp"

namespace dvp::cli {

sim::Scenario load_scenario_with_weights(const std::string& scenario, const std::string& weights_file) {
  sim::Weights base = sim::default_weights();
  if (!weights_file.empty()) {
    std::ifstream in(weights_file, std::ios::binary);
    if (!in) throw InputError(weights_file, "cannot open weight file (missing or unreadable)");
    std::stringstream text;
    text << in.rdbuf();
    base = sim::parse_weights(text.str(), weights_file, base);
  }
  return sim::load_scenario(scenario, base);
}

std::string outcome_line(const sim::RunRecord& r) {
  return reports::outcome_line(r.scenario.name, reports::compute_metrics(r));
}

}  // namespace dvp::cli

