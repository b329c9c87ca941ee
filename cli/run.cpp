// dvp run SCENARIO.toml -o RUN.json [--threads N] [--weights FILE]

#include <fmt/format.h>

#include "commands.hpp"
#include "dvp/pipeline/run_file.hpp"
#include "option_checks.hpp"
#include "scenario_args.hpp"

namespace dvp::cli {

namespace {

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp run scenarios/fig1_two_mevs.toml -o run.json",
                     "dvp run scenarios/fig5_race_offset_5m.toml --set duration_s=8 --set "
                     "weights.overlap_planned=500 -o race.json"});
  struct Args {
    std::string scenario, output;
    int threads = 0;
    ScenarioArgs scenario_args;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("scenario", args->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("-o,--output", args->output, "Run record to write (JSON)")->required();
  cmd->add_option("--threads", args->threads, "Planning threads (0: all cores)")
      ->check(whole_number(0));
  add_scenario_options(*cmd, args->scenario_args);
  cmd->callback([args] {
    const record::RunRecord record = pipeline::run_scenario_file(
        {args->scenario, args->output, args->threads, args->scenario_args.load_options()});
    fmt::print("{}\n", outcome_line(record));
  });
}

}  // namespace

const Command kRunCommand{"run", "Simulate a scenario and record every step to run.json",
                          add_options};

}  // namespace dvp::cli
