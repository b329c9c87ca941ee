#pragma once
// Results in the formats CI systems show on their job pages (values in, text out):
//   - JUnit XML (`dvp golden check --junit FILE`): one <testcase> per golden case, a
//     <failure> for a mismatch or a missing baseline (mismatch count, budget, the actual
//     and diff images), an <error> for a case that could not be drawn or read; the shape
//     Jenkins, GitLab and GitHub's test reporters read (tests/reports/data/junit.xsd).
//   - Markdown (`--summary-md FILE`, for GitHub's $GITHUB_STEP_SUMMARY or a merge-request
//     note): a short table, failing cases first, with the diff image inline when it sits
//     in the Markdown file's folder or below; and the same table for a sweep.
#include <filesystem>
#include <string>

#include "dvp/golden/check.hpp"
#include "dvp/reports/sweep.hpp"

namespace dvp::reports {

std::string golden_junit(const golden::CheckReport& report);

// Image paths are written relative to `markdown_dir` (where the file will be).
std::string golden_summary_markdown(const golden::CheckReport& report,
                                    const std::filesystem::path& markdown_dir);

std::string sweep_summary_markdown(const SweepSummary& summary);

}  // namespace dvp::reports
