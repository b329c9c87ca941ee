// check / update runners and the golden.html page (see check.hpp).
#include "dvp/golden/check.hpp"

#include <fmt/format.h>

#include <exception>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/image/png.hpp"

namespace dvp::golden {
namespace {

namespace fs = std::filesystem;

// Files for a case under the output folder: <dir>/<backend>/<scenario>/step-NNNN-<what>.png
fs::path output_file(const fs::path& dir, const GoldenCase& c, const char* what) {
  return dir / (c.id + "-" + what + ".png");
}

std::string describe_diff(const Diff& d, const Tolerance& t) {
  std::string text = fmt::format(
      "{} mismatched pixels, budget {} ({}); {} anti-aliased; max delta {:.3f}", d.mismatched,
      d.budget, t.describe(), d.anti_aliased, threshold_of_delta(d.max_delta));
  if (d.mismatch_bounds) {
    const Region& r = *d.mismatch_bounds;
    text += fmt::format("; mismatches within x {}..{}, y {}..{}", r.x0, r.x1, r.y0, r.y1);
  }
  return text;
}

void write_failure_files(CaseOutcome& o, const image::Image& actual, const Diff* diff,
                         const fs::path& dir) {
  if (dir.empty()) return;
  const GoldenCase& c = o.golden_case;
  prepare_output_folder(output_file(dir, c, "actual").parent_path());
  o.actual_file = output_file(dir, c, "actual");
  image::write_png(actual, o.actual_file);
  if (diff != nullptr && diff->diff_image) {
    o.diff_file = output_file(dir, c, "diff");
    image::write_png(*diff->diff_image, o.diff_file);
  }
  std::error_code ec;
  if (fs::is_regular_file(c.baseline, ec)) {
    o.baseline_copy = output_file(dir, c, "baseline");
    try {
      write_atomically(o.baseline_copy, [&](const fs::path& file) {
        fs::copy_file(c.baseline, file, fs::copy_options::overwrite_existing);
      });
    } catch (const std::exception&) {
      o.baseline_copy.clear();  // the page then shows "baseline (none)"
    }
  }
}

}  // namespace

const char* to_string(CaseStatus status) {
  switch (status) {
    case CaseStatus::kPass:
      return "pass";
    case CaseStatus::kFail:
      return "FAIL";
    case CaseStatus::kMissing:
      return "MISSING";
    case CaseStatus::kError:
      return "ERROR";
  }
  return "?";
}

int CheckReport::count(CaseStatus status) const {
  int n = 0;
  for (const auto& o : outcomes) n += o.status == status ? 1 : 0;
  return n;
}

bool CheckReport::passed() const {
  return count(CaseStatus::kPass) == static_cast<int>(outcomes.size());
}

std::string CheckReport::summary() const {
  return fmt::format("{} cases: {} passed, {} failed, {} missing, {} errors", outcomes.size(),
                     count(CaseStatus::kPass), count(CaseStatus::kFail),
                     count(CaseStatus::kMissing), count(CaseStatus::kError));
}

CaseOutcome check_case(const GoldenCase& c, const image::Image& actual,
                       const fs::path& output_dir) {
  CaseOutcome o;
  o.golden_case = c;
  std::error_code ec;
  if (!fs::exists(c.baseline, ec)) {
    o.status = CaseStatus::kMissing;
    o.message = fmt::format("baseline {} does not exist", c.baseline.string());
    write_failure_files(o, actual, nullptr, output_dir);
    return o;
  }
  image::Image baseline;
  try {
    baseline = image::read_png(c.baseline);
  } catch (const InputError& e) {
    o.status = CaseStatus::kError;
    o.message = fmt::format("cannot read the baseline: {}", e.what());
    write_failure_files(o, actual, nullptr, output_dir);
    return o;
  }
  CompareOptions options = c.tolerance.compare_options();
  options.want_diff_image = !output_dir.empty();
  try {
    Diff diff = compare(actual, baseline, options);
    o.status = diff.within_budget ? CaseStatus::kPass : CaseStatus::kFail;
    if (o.status == CaseStatus::kFail) {
      o.message = describe_diff(diff, c.tolerance);
      write_failure_files(o, actual, &diff, output_dir);
    }
    diff.diff_image.reset();
    o.diff = std::move(diff);
  } catch (const SizeMismatch& e) {
    o.status = CaseStatus::kFail;
    o.message = fmt::format("size differs: actual {}x{}, baseline {}x{}", e.actual_width,
                            e.actual_height, e.baseline_width, e.baseline_height);
    write_failure_files(o, actual, nullptr, output_dir);
  }
  return o;
}

void prepare_output_folder(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError(dir.string(), "cannot write: exists and is not a folder");
  }
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) {
    // A parent that is a file, or no permission.
    throw InputError(dir.string(), fmt::format("cannot create the folder: {}",
                                               ec ? ec.message() : "unknown error"));
  }
}

CheckReport check(const Manifest& manifest, const std::vector<GoldenCase>& cases,
                  const FrameSource& frames, const CheckOptions& options) {
  // Before rendering anything: a bad output folder is reported at once.
  if (!options.output_dir.empty()) prepare_output_folder(options.output_dir);
  CheckReport report;
  for (const auto& c : cases) {
    std::optional<image::Image> actual;
    try {
      actual = frames(c);
    } catch (const std::exception& e) {
      CaseOutcome o;
      o.golden_case = c;
      o.status = CaseStatus::kError;
      o.message = fmt::format("rendering failed: {}", e.what());
      report.outcomes.push_back(std::move(o));
      continue;
    }
    report.outcomes.push_back(check_case(c, *actual, options.output_dir));
  }
  if (!report.passed()) {
    std::error_code ec;
    if (fs::is_regular_file(manifest.versions_file(), ec)) {
      try {
        report.version_differences =
            version_differences(read_versions(manifest.versions_file()), options.machine_versions);
      } catch (const InputError& e) {
        report.version_differences.push_back(e.what());
      }
    } else {
      report.version_differences.push_back(
          fmt::format("{} does not exist: the versions that drew the baselines are unknown",
                      manifest.versions_file().string()));
    }
  }
  return report;
}

std::string failure_text(const CaseOutcome& o,
                         const std::vector<std::string>& version_differences) {
  std::string text = fmt::format("{} {}: {}", to_string(o.status), o.golden_case.id, o.message);
  if (!o.actual_file.empty()) text += fmt::format("; actual {}", o.actual_file.string());
  if (!o.diff_file.empty()) text += fmt::format("; diff {}", o.diff_file.string());
  const std::vector<std::string> differences =
      differences_for_backend(version_differences, o.golden_case.backend);
  if (!differences.empty() && o.status != CaseStatus::kMissing) {
    text += fmt::format("; library versions differ from the baselines' ({})",
                        fmt::join(differences, "; "));
  }
  text += o.status == CaseStatus::kMissing
              ? fmt::format("; to create it: dvp golden update --missing-only {}", o.golden_case.id)
              : fmt::format("; if the change is intended: dvp golden update {}", o.golden_case.id);
  return text;
}

UpdateReport update(const Manifest& manifest, const std::vector<GoldenCase>& cases,
                    const FrameSource& frames, const UpdateOptions& options) {
  // Every target is checked before any baseline is written, so a folder, a FIFO or a
  // read-only folder where one belongs leaves all of them as they were.
  for (const auto& c : cases) {
    std::error_code ec;
    if (!(options.missing_only && fs::exists(c.baseline, ec))) check_file_target(c.baseline);
  }
  if (!options.machine_versions.empty()) check_file_target(manifest.versions_file());
  UpdateReport report;
  for (const auto& c : cases) {
    std::error_code ec;
    const bool exists = fs::exists(c.baseline, ec);
    if (exists && options.missing_only) {
      report.unchanged.push_back(c.id);
      continue;
    }
    std::optional<image::Image> actual;
    try {
      actual = frames(c);
    } catch (const std::exception& e) {
      report.errors.push_back(fmt::format("{}: rendering failed: {}", c.id, e.what()));
      continue;
    }
    std::string reason = "new";
    if (exists) {
      try {
        const Diff d = compare(*actual, image::read_png(c.baseline), c.tolerance.compare_options());
        if (d.within_budget) {
          report.unchanged.push_back(c.id);
          continue;
        }
        reason = "changed: " + describe_diff(d, c.tolerance);
      } catch (const SizeMismatch& e) {
        reason = fmt::format("changed size: {}x{} (was {}x{})", e.actual_width, e.actual_height,
                             e.baseline_width, e.baseline_height);
      } catch (const InputError& e) {
        reason = fmt::format("replaced an unreadable baseline ({})", e.what());
      }
    }
    prepare_output_folder(c.baseline.parent_path());
    image::write_png(*actual, c.baseline, options.zlib_level);
    report.changed.push_back({c.id, c.baseline, reason});
  }
  if (!report.changed.empty() && !options.machine_versions.empty()) {
    write_versions(options.machine_versions, manifest.versions_file());
  }
  return report;
}

}  // namespace dvp::golden
