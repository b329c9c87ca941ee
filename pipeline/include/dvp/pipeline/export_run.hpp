#pragma once
// `dvp export` as a library call: a run record as tidy CSV tables
// (reports/tidy_export.hpp) or a CommonRoad 2020a scenario
// (reports/commonroad_export.hpp).
#include <string>

namespace dvp::pipeline {

struct ExportOptions {
  std::string run;             // the run record (run.json)
  std::string format = "csv";  // csv or commonroad ("parquet" is refused with the reason)
  std::string output;          // the table of vehicle states per step, or the scenario
  std::string points;          // csv only, optional: the long table of predicted points
};

struct ExportResult {};

// Checks every output before any is written and writes each atomically: bad input
// throws InputError and leaves no file. With `points`, both tables or neither.
ExportResult export_run(const ExportOptions& options);

}  // namespace dvp::pipeline
