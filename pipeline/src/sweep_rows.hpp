#pragma once
// A sweep run's row (reports/sweep.hpp) as the metrics of its record make it, as JSON,
// and as the run file DIR/runs/<index>.json keeps it (pipeline/sweep.hpp).
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dvp/pipeline/sweep.hpp"
#include "dvp/record/record.hpp"
#include "dvp/reports/sweep.hpp"

namespace dvp::pipeline::sweep_internal {

// The row of run `index` (scenario x variant) from its record and wall time.
reports::SweepRow row_of(std::size_t index, const std::string& scenario, const std::string& variant,
                         const record::RunRecord& record, double wall_s);

nlohmann::json row_json(const reports::SweepRow& r, const std::vector<std::string>& overrides);
reports::SweepRow row_from_json(const nlohmann::json& j);

// The text of a run file for a row (row_json's text) of a sweep of inputs `inputs`.
std::string run_file_text(const std::string& row_text, const std::string& inputs);
SweepRunFile read_run_file(const std::filesystem::path& file);
// DIR/runs/<index>.json
std::filesystem::path run_file(const std::filesystem::path& dir, std::size_t index);

}  // namespace dvp::pipeline::sweep_internal
