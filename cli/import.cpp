// dvp import csv STATES.csv -o SCENARIO.toml [--name NAME] [--lanes N] [--lane-width M]
//                [--duration S]
// Initial states from a plain CSV (sim/states_csv.hpp: columns id, kind, x, speed, lane
// or y, optionally heading, mode, length_m, width_m) as a scenario file `dvp run`
// accepts. The scenario is checked as `dvp run` would check it before anything is
// written; bad input (exit 2) names FILE:LINE and leaves no file.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/pipeline/run_file.hpp"
#include "dvp/record/commonroad.hpp"
#include "dvp/record/limits.hpp"
#include "dvp/record/states_csv.hpp"
#include "option_checks.hpp"

namespace dvp::cli {

namespace {

// dvp import commonroad FILE.xml -o SCENARIO.toml [--mev ego|all|none|ID,...] [--duration S]
//                       [--name NAME]
void add_commonroad(CLI::App* import) {
  auto* cmd = import->add_subcommand(
      "commonroad",
      "A CommonRoad scenario (2018b, 2020a): its straight road, recorded vehicles replayed");
  set_examples(cmd,
               {"dvp import commonroad tests/data/commonroad/USA_US101-3_3_T-1.xml -o us101.toml",
                "dvp import commonroad tests/data/commonroad/USA_US101-3_3_T-1.xml --mev all -o "
                "us101-all.toml"});
  struct Args {
    std::string xml, output, name, mev = "ego";
    double duration_s = 0.0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("scenario", args->xml, "CommonRoad scenario file (XML; docs/commonroad.md)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Scenario file to write (TOML)")->required();
  cmd->add_option("--mev", args->mev,
                  "Which vehicles plan: ego (the planning problem's), all (every recorded car "
                  "too), none (the ego "
                  "left out: the recording alone), or ego plus obstacle ids (ID,ID,...)")
      ->capture_default_str();
  auto* duration =
      cmd->add_option("--duration", args->duration_s,
                      "Simulated time (s; default: the recording's)")
          ->check(finite_number(record::limits::kDurationS.min, record::limits::kDurationS.max));
  cmd->add_option("--name", args->name, "Scenario name (default: the file's benchmarkID)");
  cmd->callback([args, duration] {
    record::CommonRoadOptions options{args->name, args->mev, std::nullopt};
    if (duration->count() > 0) options.duration_s = args->duration_s;
    const auto imported = pipeline::import_commonroad_file(args->xml, args->output, options);
    const auto& s = imported.summary;
    fmt::print(
        "{}: {} lanes of {:.2f} m (straight within {:.2f} m over {:.0f} m), {} MEVs, {} replayed, "
        "{} "
        "stationary, {} left out, {} s\n",
        escape_control(args->output), s.lanes, s.lane_width_m, s.boundary_offset_m,
        s.section_length_m, s.mevs, s.replayed, s.stationary,
        s.off_section + s.late + s.not_vehicles, s.duration_s);
  });
}

void add_options(CLI::App* import) {
  import->require_subcommand(1);
  set_examples(import,
               {"dvp import commonroad tests/data/commonroad/USA_US101-3_3_T-1.xml -o us101.toml",
                "dvp import csv states.csv --lanes 3 -o states.toml"});
  auto* cmd = import->add_subcommand(
      "csv", "Initial states (id, kind, x, speed, lane or y) as a scenario TOML");
  set_examples(cmd, {"dvp import csv states.csv --lanes 3 -o states.toml"});
  struct Args {
    std::string csv, output, name;
    record::StatesCsvOptions options;
  };
  auto args = std::make_shared<Args>();
  namespace lim = record::limits;
  cmd->add_option("states", args->csv,
                  "CSV of initial states, one vehicle a row (docs/scenarios.md)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Scenario file to write (TOML)")->required();
  cmd->add_option("--name", args->name,
                  "Scenario name (default: the CSV's file name without .csv)");
  cmd->add_option("--lanes", args->options.lanes, "Lanes of the road")
      ->check(whole_number(static_cast<std::int64_t>(lim::kLanes.min),
                           static_cast<std::int64_t>(lim::kLanes.max)))
      ->capture_default_str();
  cmd->add_option("--lane-width", args->options.lane_width_m, "Lane width (m)")
      ->check(finite_number(lim::kLaneWidthM.min, lim::kLaneWidthM.max))
      ->capture_default_str();
  cmd->add_option("--duration", args->options.duration_s, "Simulated time (s)")
      ->check(finite_number(lim::kDurationS.min, lim::kDurationS.max))
      ->capture_default_str();
  cmd->callback([args] {
    record::StatesCsvOptions options = args->options;
    options.name =
        args->name.empty() ? std::filesystem::path(args->csv).stem().string() : args->name;
    const auto converted = pipeline::import_states_csv_file(args->csv, args->output, options);
    fmt::print("{}: {} vehicles, {} lanes of {} m, {} s\n", escape_control(args->output),
               converted.scenario.vehicles.size(), options.lanes, options.lane_width_m,
               options.duration_s);
  });
  add_commonroad(import);
}

}  // namespace

const Command kImportCommand{"import", "Convert other tools' data into dvpsim's formats",
                             add_options};

}  // namespace dvp::cli
