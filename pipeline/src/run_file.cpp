#include "dvp/pipeline/run_file.hpp"

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::pipeline {

record::RunRecord run_scenario_file(const RunFileOptions& options) {
  const record::Scenario scenario = record::load_scenario(options.scenario, options.load);
  record::RunRecord run = sim::simulate(scenario, {options.threads});
  record::write_run(run, options.output, options.threads);
  return run;
}

record::ImportedCommonRoad import_commonroad_file(const std::filesystem::path& xml,
                                                  const std::filesystem::path& output,
                                                  const record::CommonRoadOptions& options) {
  resolve_output(output);
  auto imported =
      record::import_commonroad(read_whole_file(xml, "CommonRoad scenario"), xml.string(), options);
  write_file_atomically(output, imported.toml_text);
  return imported;
}

record::ConvertedScenario import_states_csv_file(const std::filesystem::path& csv,
                                                 const std::filesystem::path& output,
                                                 const record::StatesCsvOptions& options) {
  resolve_output(output);
  auto converted =
      record::convert_states_csv(read_whole_file(csv, "states CSV"), csv.string(), options);
  write_file_atomically(output, converted.toml_text);
  return converted;
}

}  // namespace dvp::pipeline
