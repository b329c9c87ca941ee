#pragma once
// `dvp check` as a library call: each scenario is run and the acceptance criteria its
// [[expect]] tables declare (record/criteria.hpp) are measured.
#include <functional>
#include <string>
#include <vector>

#include "dvp/record/criteria.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::pipeline {

struct CheckOptions {
  std::vector<std::string> files;  // scenario files, in the order they are checked
  record::LoadOptions load;        // the work budget and `--set` overrides, for every file
};

// One scenario file's verdicts.
struct ScenarioCheck {
  std::string file;
  bool declares_criteria = false;  // false: not run (it cannot pass acceptance)
  std::string outcome_line;        // reports::outcome_line of its run
  std::vector<record::CriterionResult> criteria;
};

struct CheckResult {
  std::vector<ScenarioCheck> scenarios;  // in the order of CheckOptions::files
  // A file without criteria counts as one failed criterion of `total` and as `empty`;
  // open criteria that fail as expected count as `open` (skipped), not passed.
  int failed = 0;
  int total = 0;
  int empty = 0;
  int open = 0;
};
using ScenarioCheckFn = std::function<void(const ScenarioCheck&)>;

// Loads every file first (a file that does not load throws InputError before anything
// runs), then runs them in turn; `checked`, when given, is called with each file's
// verdicts as soon as they are known.
CheckResult check_scenarios(const CheckOptions& options, const ScenarioCheckFn& checked = {});

}  // namespace dvp::pipeline
