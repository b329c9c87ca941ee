// export_run: run.json -> tidy CSV tables or a CommonRoad scenario.
#include "dvp/pipeline/export_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <system_error>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/record/record.hpp"
#include "dvp/reports/commonroad_export.hpp"
#include "dvp/reports/tidy_export.hpp"

namespace dvp::pipeline {
namespace {

void export_commonroad(const ExportOptions& options) {
  if (!options.points.empty())
    throw InputError("--points", "is for --format csv (a CommonRoad file has no plans)");
  resolve_output(options.output);
  const record::RunRecord run = record::read_run(options.run);
  // The scenario's date attribute: today, in UTC.
  const auto today = std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now());
  const std::chrono::year_month_day ymd{today};
  const std::string date =
      fmt::format("{:04}-{:02}-{:02}", static_cast<int>(ymd.year()),
                  static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()));
  write_file_atomically(options.output, reports::commonroad_xml(run, date));
}

void export_csv(const ExportOptions& options) {
  if (!options.points.empty()) {
    std::error_code ec;
    if (std::filesystem::path(options.points) == std::filesystem::path(options.output) ||
        std::filesystem::equivalent(options.points, options.output, ec)) {
      throw InputError("--points", fmt::format("'{}' is also the -o file", options.points));
    }
    resolve_output(options.points);
  }
  resolve_output(options.output);
  const record::RunRecord run = record::read_run(options.run);
  // Both outputs or neither: -o is renamed into place only once --points is written, so
  // a failure there leaves the old -o file as it was.
  const std::string steps = reports::vehicle_steps_csv(run);
  write_atomically(options.output, [&](const std::filesystem::path& file) {
    write_bytes(file, steps, options.output);
    if (!options.points.empty())
      write_file_atomically(options.points, reports::predicted_points_csv(run));
  });
}

}  // namespace

ExportResult export_run(const ExportOptions& options) {
  if (options.format == "parquet") {
    throw InputError("--format",
                     "parquet is not available: Debian 12 packages no Apache Arrow/Parquet library "
                     "(libarrow, pyarrow); use --format csv");
  }
  if (options.format == "commonroad") {
    export_commonroad(options);
  } else if (options.format == "csv") {
    export_csv(options);
  } else {
    throw InputError("--format", fmt::format("unknown format '{}' (expected csv or commonroad)",
                                             options.format));
  }
  return {};
}

}  // namespace dvp::pipeline
