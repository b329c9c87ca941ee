#include "scenario_args.hpp"

#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/base/toml_text.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/reports/metrics.hpp"

namespace dvp::cli {

sim::Scenario load_scenario_with_weights(const std::string& scenario, const std::string& weights_file) {
  sim::Weights base = sim::default_weights();
  if (!weights_file.empty()) {
    const std::string text = read_whole_file(weights_file, "weight file");
    // An empty file (or one of comments only) would silently be the defaults: a tuning
    // run then scores the wrong candidate. A weight file sets at least one weight.
    if (parse_toml(text, weights_file).empty()) {
      throw InputError(weights_file, "the weight file sets no weight (expected lines like 'overlap_hdv = 80.0')");
    }
    base = sim::parse_weights(text, weights_file, base);
  }
  return sim::load_scenario(scenario, base);
}

std::string outcome_line(const sim::RunRecord& r) {
  return reports::outcome_line(r.scenario.name, reports::compute_metrics(r));
}

}  // namespace dvp::cli
