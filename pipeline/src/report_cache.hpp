#pragma once
// A report redoes only what changed: each use-case's folder keeps the key of what made it
// (report-cache.json), and a later report whose key for that use-case is the same, and
// whose folder and page are as that report left them, reuses them instead of simulating,
// drawing and encoding again (docs/cli.md#only-what-changed-is-redone).
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dvp/pipeline/report.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::pipeline {

// The key of one use-case: a digest of every input its folder and page depend on — this
// dvp binary's bytes, both scenarios as run records hold them (weights, planner settings
// and overrides included), the page's file names, every drawing and encoding option, the
// libraries and font that draw and encode (`versions`), and what its golden check reads.
// Empty when a use-case cannot be keyed (a golden check without golden_inputs, a binary
// that cannot be read): it is then always made anew.
std::string use_case_key(const record::Scenario& scenario, const record::Scenario* non_cooperative,
                         const std::filesystem::path& scenario_file, const std::string& stem,
                         const ReportOptions& options,
                         const std::vector<std::pair<std::string, std::string>>& versions);

// The use-case left in out_dir by a report with the same key, if its folder and page are
// still as that report wrote them (every file there, of the size it had, the page's bytes).
std::optional<UseCaseResult> reused_use_case(const std::filesystem::path& out_dir,
                                             const std::string& stem, const std::string& key);

// Records the key of a use-case just made, with what the index and the summary need of it.
void keep_use_case(const std::filesystem::path& out_dir, const std::string& stem,
                   const std::string& key, const UseCaseResult& result);

}  // namespace dvp::pipeline
