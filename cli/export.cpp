// dvp export RUN.json --format csv -o STEPS.csv [--points POINTS.csv]
// dvp export RUN.json --format commonroad -o OUT.xml
// A run record as tidy tables (reports/tidy_export.hpp): one row per vehicle per step,
// and with --points the long table of every broadcast prediction point; or as a
// CommonRoad 2020a scenario (reports/commonroad_export.hpp). Every output is checked
// before any is written, and each is written atomically, so bad input (exit 2) leaves
// no file.
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/record/record.hpp"
#include "dvp/reports/commonroad_export.hpp"
#include "dvp/reports/tidy_export.hpp"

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
    if (args->format == "parquet") {
      throw InputError(
          "--format",
          "parquet is not available: Debian 12 packages no Apache Arrow/Parquet library "
          "(libarrow, pyarrow); use --format csv");
    }
    if (args->format == "commonroad") {
      if (!args->points.empty())
        throw InputError("--points", "is for --format csv (a CommonRoad file has no plans)");
      resolve_output(args->output);
      const record::RunRecord run = record::read_run(args->run);
      // The scenario's date attribute: today, in UTC.
      const auto today = std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now());
      const std::chrono::year_month_day ymd{today};
      const std::string date =
          fmt::format("{:04}-{:02}-{:02}", static_cast<int>(ymd.year()),
                      static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()));
      write_file_atomically(args->output, reports::commonroad_xml(run, date));
      return;
    }
    if (args->format != "csv") {
      throw InputError("--format", fmt::format("unknown format '{}' (expected csv or commonroad)",
                                               args->format));
    }
    if (!args->points.empty()) {
      std::error_code ec;
      if (std::filesystem::path(args->points) == std::filesystem::path(args->output) ||
          std::filesystem::equivalent(args->points, args->output, ec)) {
        throw InputError("--points", fmt::format("'{}' is also the -o file", args->points));
      }
      resolve_output(args->points);
    }
    resolve_output(args->output);
    const record::RunRecord run = record::read_run(args->run);
    // Both outputs or neither: -o is renamed into place only once --points is written, so
    // a failure there leaves the old -o file as it was.
    const std::string steps = reports::vehicle_steps_csv(run);
    write_atomically(args->output, [&](const std::filesystem::path& file) {
      write_bytes(file, steps, args->output);
      if (!args->points.empty())
        write_file_atomically(args->points, reports::predicted_points_csv(run));
    });
  });
}

}  // namespace

const Command kExportCommand{
    "export", "Write a run record as tidy CSV tables or a CommonRoad scenario", add_options};

}  // namespace dvp::cli
