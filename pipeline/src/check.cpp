// check_scenarios: scenario -> simulate -> the criteria of its [[expect]] tables.
#include "dvp/pipeline/check.hpp"

#include "dvp/reports/metrics.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::pipeline {

CheckResult check_scenarios(const CheckOptions& options, const ScenarioCheckFn& checked) {
  std::vector<record::Scenario> scenarios;
  for (const auto& f : options.files) scenarios.push_back(record::load_scenario(f, options.load));
  CheckResult result;
  for (std::size_t i = 0; i < options.files.size(); ++i) {
    ScenarioCheck check;
    check.file = options.files[i];
    if (scenarios[i].expect.empty()) {
      ++result.empty;
      ++result.failed;
      ++result.total;
    } else {
      check.declares_criteria = true;
      const auto run = sim::simulate(scenarios[i]);
      check.outcome_line = reports::outcome_line(run.scenario.name, reports::compute_metrics(run));
      check.criteria = record::evaluate_criteria(run);
      for (const auto& r : check.criteria) {
        result.failed += !r.accepted();
        result.open += !r.open.empty() && !r.pass;
        ++result.total;
      }
    }
    if (checked) checked(check);
    result.scenarios.push_back(std::move(check));
  }
  return result;
}

}  // namespace dvp::pipeline
