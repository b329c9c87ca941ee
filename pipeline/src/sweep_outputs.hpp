#pragma once
// What a sweep or a merge writes from its rows (pipeline/sweep.hpp): results.csv,
// summary.json, the plots, index.html and the worst runs' use-case pages.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dvp/pipeline/sweep.hpp"

namespace dvp::pipeline::sweep_internal {

// Fills result.summary from result.rows and writes every output into `dir`; `files`
// maps each scenario name to its file, `overrides` holds each row's.
void write_outputs(const std::filesystem::path& dir, const std::string& name,
                   const std::vector<std::string>& variants,
                   const std::map<std::string, std::filesystem::path>& files,
                   const std::vector<std::vector<std::string>>& overrides,
                   const SweepOptions& options, SweepResult& result,
                   const SweepProgressFn& progress);

}  // namespace dvp::pipeline::sweep_internal
