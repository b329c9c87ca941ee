#pragma once
// `dvp run` and `dvp import` as library calls: a scenario file simulated into its run
// record, and a CommonRoad file or a CSV of states converted into a scenario file. Each
// writes its output atomically (temporary name, then rename); bad input throws
// InputError and leaves no file.
#include <filesystem>

#include "dvp/record/commonroad.hpp"
#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/record/states_csv.hpp"

namespace dvp::pipeline {

struct RunFileOptions {
  std::filesystem::path scenario;
  std::filesystem::path output;  // run.json
  int threads = 0;               // planning threads, and those that write the record (0: all)
  record::LoadOptions load;
};
// Loads the scenario, simulates it and writes its record; returns the record.
record::RunRecord run_scenario_file(const RunFileOptions& options);

// Reads `xml` and writes its scenario file to `output`.
record::ImportedCommonRoad import_commonroad_file(const std::filesystem::path& xml,
                                                  const std::filesystem::path& output,
                                                  const record::CommonRoadOptions& options);
// Reads `csv` and writes its scenario file to `output`.
record::ConvertedScenario import_states_csv_file(const std::filesystem::path& csv,
                                                 const std::filesystem::path& output,
                                                 const record::StatesCsvOptions& options);

}  // namespace dvp::pipeline
