// dvp check [SCENARIOS...]: runs each scenario and measures the acceptance criteria its
// [[expect]] tables declare (sim/criteria.hpp), one line per criterion with its measured
// value, for tuning and for acceptance. Exit 1 if any criterion fails or a file declares
// none; exit 2, before anything runs, for a file that does not load.
#include "dvp/pipeline/check.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/pipeline/report.hpp"
#include "dvp/record/criteria.hpp"
#include "scenario_args.hpp"

namespace dvp::cli {

namespace {

// "  pass <description> measured 1.234  (detail) -- paper": scripts/dvp_check.py reads
// the status word, the description and the measured value.
std::string criterion_line(const record::CriterionResult& r) {
  // An open criterion (a known deviation) reads "open" while it fails as expected and
  // "FIXED" once it holds, which fails the check until its `open` note is removed.
  const char* status = r.open.empty() ? (r.pass ? "pass" : "FAIL") : (r.pass ? "FIXED" : "open");
  std::string line =
      fmt::format("  {} {:<66} measured {:.3f}", status, escape_control(r.description), r.measured);
  if (!r.detail.empty()) line += fmt::format("  ({})", escape_control(r.detail));
  if (!r.paper.empty()) line += fmt::format("  -- {}", escape_control(r.paper));
  if (!r.open.empty()) line += fmt::format("  [open: {}]", escape_control(r.open));
  return line;
}

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp check scenarios/fig1_two_mevs.toml",
                     "dvp check scenarios/fig*.toml scenarios/near_symmetric/*.toml"});
  struct Args {
    std::vector<std::string> scenarios;
    ScenarioArgs scenario_args;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("scenarios", args->scenarios, "Scenario files (default: the built-in suite)");
  add_scenario_options(*cmd, args->scenario_args);
  cmd->callback([args] {
    pipeline::CheckOptions options;
    options.load = args->scenario_args.load_options();
    options.files = args->scenarios;
    if (options.files.empty()) {
      for (const auto& f : pipeline::suite_scenarios(tree_in_use().scenarios_dir()))
        options.files.push_back(f.string());
    }
    const pipeline::CheckResult result =
        pipeline::check_scenarios(options, [](const pipeline::ScenarioCheck& c) {
          if (!c.declares_criteria) {
            fmt::print("{}: no [[expect]] criteria\n", escape_control(c.file));
            return;
          }
          fmt::print("{}\n", c.outcome_line);
          for (const auto& r : c.criteria) fmt::print("{}\n", criterion_line(r));
        });
    const int failed = result.failed, total = result.total, empty = result.empty;
    // Open criteria that fail as expected are counted as skipped, not passed.
    fmt::print("{} passed, {} failed, {} skipped\n", total - failed - result.open, failed,
               result.open);
    if (failed || empty) {
      throw CheckFailed(empty ? fmt::format("{} of {} criteria failed, {} file(s) declaring none",
                                            failed - empty, total - empty, empty)
                              : fmt::format("{} of {} criteria failed", failed, total));
    }
  });
}

}  // namespace

const Command kCheckCommand{
    "check", "Run scenarios and measure each acceptance criterion they declare ([[expect]])",
    add_options};

}  // namespace dvp::cli
