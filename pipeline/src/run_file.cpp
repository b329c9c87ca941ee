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

namespace {

// Reads `input` (a `what`), converts it and writes the scenario file it gives to `output`,
// whose folder is checked first.
template <typename Convert>
auto converted_file(const std::filesystem::path& input, const std::filesystem::path& output,
                    std::string_view what, Convert&& convert) {
  resolve_output(output);
  auto converted = convert(read_whole_file(input, what), input.string());
  write_file_atomically(output, converted.toml_text);
  return converted;
}

}  // namespace

record::ImportedCommonRoad import_commonroad_file(const std::filesystem::path& xml,
                                                  const std::filesystem::path& output,
                                                  const record::CommonRoadOptions& options) {
  return converted_file(xml, output, "CommonRoad scenario",
                        [&](const std::string& text, const std::string& where) {
                          return record::import_commonroad(text, where, options);
                        });
}

record::ConvertedScenario import_states_csv_file(const std::filesystem::path& csv,
                                                 const std::filesystem::path& output,
                                                 const record::StatesCsvOptions& options) {
  return converted_file(csv, output, "states CSV",
                        [&](const std::string& text, const std::string& where) {
                          return record::convert_states_csv(text, where, options);
                        });
}

}  // namespace dvp::pipeline
