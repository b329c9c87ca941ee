// dvp export RUN.json --format csv -o STEPS.csv [--points POINTS.csv]
// dvp export RUN.json --format commonroad -o OUT.xml
// A run record as tidy tables (reports/tidy_export.hpp): one row per vehicle per step,
// and with --points the long table of every broadcast prediction point; or as a
// CommonRoad 2020a scenario (reports/commonroad_export.hpp). Every output is checked
// before any is written, and each is written atomically, so bad input (exit 2) leaves
// no file.
#include <memory>
#include <string>

#include "commands.hpp"
#include "dvp/pipeline/export_run.hpp"

namespace dvp::cli {

namespace {

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp export run.json -o states.csv --points points.csv",
                     "dvp export run.json --format commonroad -o run.xml"});
  struct Args {
    std::string run, format = "csv", output, points;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("run", args->run, "Run record (run.json)")->required();
  cmd->add_option("--format", args->format,
                  "csv, or commonroad (a CommonRoad 2020a scenario, docs/commonroad.md); parquet "
                  "is not available: "
                  "see docs/python.md")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Table of vehicle states per step to write")
      ->required();
  cmd->add_option(
      "--points", args->points,
      "Also write the long table of predicted points (step, id, trajectory, k, t, x, y) here");
  cmd->callback([args] {
    pipeline::export_run({args->run, args->format, args->output, args->points});
  });
}

}  // namespace

const Command kExportCommand{
    "export", "Write a run record as tidy CSV tables or a CommonRoad scenario", add_options};

}  // namespace dvp::cli
