#pragma once
// `dvp golden check` and `dvp golden update` as library calls. The caller supplies the
// pictures through a FrameSource (golden never renders: docs/design.md#layers), so the same code
// serves the command line, the GoogleTest suite and tests with fake frames.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dvp/golden/compare.hpp"
#include "dvp/golden/manifest.hpp"
#include "dvp/golden/versions.hpp"
#include "dvp/image/image.hpp"

namespace dvp::golden {

using FrameSource = std::function<image::Image(const GoldenCase&)>;

enum class CaseStatus { kPass, kFail, kMissing, kError };
const char* to_string(CaseStatus status);

struct CaseOutcome {
  GoldenCase golden_case;
  CaseStatus status = CaseStatus::kError;
  std::optional<Diff>
      diff;             // when both pictures were there and the sizes matched (no diff image kept)
  std::string message;  // one line: why it failed (empty on pass)
  // Written for every case that did not pass, when an output folder was given:
  std::filesystem::path actual_file, diff_file, baseline_copy;
};

struct CheckReport {
  std::vector<CaseOutcome> outcomes;
  std::vector<std::string> version_differences;  // baselines' VERSIONS vs this machine
  int count(CaseStatus status) const;
  bool passed() const;          // every case passed
  std::string summary() const;  // "12 cases: 11 passed, 1 failed, 0 missing, 0 errors"
};

struct CheckOptions {
  // Where actual, diff and baseline copies of failures go; empty: nowhere. (golden.html is
  // the reports' page of the verdicts, reports::write_golden_page.)
  std::filesystem::path output_dir;
  Versions machine_versions;  // compared with the baselines' VERSIONS on failure
};

// Compares one rendered picture with its baseline; writes the actual/diff/baseline
// copies to `output_dir` (if not empty) when it does not pass.
CaseOutcome check_case(const GoldenCase& golden_case, const image::Image& actual,
                       const std::filesystem::path& output_dir);

// Renders and checks every case (a rendering error fails that case only). Throws
// InputError before rendering anything if output_dir cannot be a folder
// (prepare_output_folder).
CheckReport check(const Manifest& manifest, const std::vector<GoldenCase>& cases,
                  const FrameSource& frames, const CheckOptions& options);

// Creates `dir` and its parents if needed; InputError naming it if it exists and is not
// a folder, or cannot be created.
void prepare_output_folder(const std::filesystem::path& dir);

// The one-line text a test or the command line prints for a failed case: what failed,
// the actual and diff files, version differences and the command that re-blesses it.
std::string failure_text(const CaseOutcome& outcome,
                         const std::vector<std::string>& version_differences);

struct UpdateOptions {
  bool missing_only = false;  // only write baselines that do not exist yet
  Versions machine_versions;  // written to VERSIONS when anything changed
  int zlib_level = 9;         // baselines live in git: small beats fast here
};

struct UpdateChange {
  std::string id;
  std::filesystem::path baseline;
  std::string reason;  // "new" or "changed: 37 mismatched pixels ..."
};

struct UpdateReport {
  std::vector<UpdateChange> changed;
  std::vector<std::string> unchanged;  // ids left alone
  std::vector<std::string> errors;     // rendering or reading problems, one line each
};

// Rewrites only the baselines that are missing or (unless missing_only) fail their
// tolerance; a baseline that passes is never rewritten, not even touched.
UpdateReport update(const Manifest& manifest, const std::vector<GoldenCase>& cases,
                    const FrameSource& frames, const UpdateOptions& options);

}  // namespace dvp::golden
