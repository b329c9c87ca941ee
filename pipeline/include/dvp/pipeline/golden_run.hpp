#pragma once
// `dvp golden diff|check|update` as library calls: two images compared, or the manifest's
// cases drawn (golden_frames.hpp) and checked against their baselines (with the pages CI
// reads), or their baselines re-blessed.
#include <filesystem>
#include <string>
#include <vector>

#include "dvp/golden/check.hpp"
#include "dvp/golden/compare.hpp"
#include "dvp/golden/manifest.hpp"

namespace dvp::pipeline {

struct ImageDiffOptions {
  std::string a;       // the baseline (faded into the diff image)
  std::string b;       // the actual picture
  std::string output;  // the diff image (.png); empty: none
  golden::CompareOptions compare;
};

// Decodes both images, compares `b` with `a` and writes the diff image when asked.
// Throws InputError for an -o that is not a .png, an unreadable image or images of
// different sizes.
golden::Diff diff_images(const ImageDiffOptions& options);

// The manifest and the cases of it to use: ids, id prefixes or scenario names (none:
// all).
struct CaseSelection {
  std::filesystem::path manifest;
  std::vector<std::string> cases;
};

struct GoldenCheckOptions {
  CaseSelection selection;
  std::filesystem::path output_dir;  // actual and diff images of failures, golden.html
  std::filesystem::path junit;       // JUnit XML of the verdicts; empty: none
  std::filesystem::path summary_md;  // a Markdown summary for a CI job; empty: none
};

struct GoldenCheckResult {
  golden::CheckReport report;
  std::filesystem::path page;  // output_dir/golden.html, empty without output_dir
};

// Every selected case drawn and compared with its baseline, then the page, the JUnit
// XML and the Markdown summary written (those asked for). Throws InputError, before
// any case is checked, for a bad manifest, selection or case.
GoldenCheckResult run_golden_check(const GoldenCheckOptions& options);

struct GoldenUpdateOptions {
  CaseSelection selection;
  bool missing_only = false;  // only write baselines that do not exist yet
};

struct GoldenUpdateResult {
  golden::UpdateReport report;
  std::filesystem::path versions_file;  // where the machine's versions are recorded
};

// Rewrites the selected baselines that are missing or (without missing_only) fail their
// tolerance, never the others. Throws InputError as run_golden_check.
GoldenUpdateResult run_golden_update(const GoldenUpdateOptions& options);

}  // namespace dvp::pipeline
