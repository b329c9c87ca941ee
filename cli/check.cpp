// dvp check [SCENARIOS...]: runs use-cases and prints every paper-behaviour check with
// its measured value (the tuning loop of issue 3). Exit 1 if any check fails.
#include <filesystem>

#include <fmt/format.h>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/pipeline/report.hpp"
#include "dvp/sim/behaviour.hpp"
#include "dvp/sim/simulator.hpp"
#include "scenario_args.hpp"

namespace dvp::cli {

namespace {

void add_options(CLI::App* cmd) {
  struct Args {
    std::vector<std::string> scenarios;
    ScenarioArgs scenario_args;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("scenarios", args->scenarios, "Scenario files (default: the built-in suite)");
  add_scenario_options(*cmd, args->scenario_args);
  cmd->callback([args] {
    const sim::LoadOptions load = args->scenario_args.load_options();
    std::vector<std::string> files = args->scenarios;
    if (files.empty()) {
      for (const auto& f : pipeline::suite_scenarios(tree_in_use().scenarios_dir())) files.push_back(f.string());
    }
    int failed = 0, total = 0;
    for (const auto& f : files) {
      const auto run = sim::simulate(sim::load_scenario(f, load));
      fmt::print("{}\n", outcome_line(run));
      for (const auto& c : sim::paper_checks(run)) {
        fmt::print("  {} {:<66} measured {:.3f}\n", c.pass ? "pass" : "FAIL", escape_control(c.name), c.measured);
        failed += !c.pass;
        ++total;
      }
    }
    fmt::print("{} passed, {} failed\n", total - failed, failed);
    if (failed) throw CheckFailed(fmt::format("{} of {} behaviour checks failed", failed, total));
  });
}

}  // namespace

const Command kCheckCommand{"check", "Run use-cases and print each paper-behaviour check (for tuning)", add_options};

}  // namespace dvp::cli
