// The report's golden check: golden::check_case on frames drawn from the use-case's run.
#include <fmt/format.h>

#include <system_error>

#include "dvp/base/digest.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/golden/check.hpp"
#include "dvp/golden/manifest.hpp"
#include "dvp/pipeline/golden_frames.hpp"
#include "dvp/pipeline/report.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

using reports::GoldenFrame;

GoldenChecker manifest_golden_checker(const fs::path& manifest_file) {
  const golden::Manifest manifest = golden::load_manifest(manifest_file);
  return [manifest](const record::RunRecord& run, const fs::path& scenario_file,
                    const fs::path& asset_dir, const std::string& asset_rel) {
    GoldenOutcome out;
    const std::vector<golden::GoldenCase> cases = manifest.cases_for_file(scenario_file);
    if (cases.empty()) {
      out.status = golden::CaseStatus::kMissing;
      out.note = "not listed in golden/manifest.toml";
      return out;
    }
    const pipeline::CaseRenderer renderer(manifest);
    const fs::path golden_dir = asset_dir / "golden";
    auto rel = [&](const fs::path& file) {
      return file.empty() ? std::string()
                          : asset_rel + "/" + file.lexically_relative(asset_dir).generic_string();
    };
    int failed = 0, missing = 0, passed = 0;
    for (const auto& c : cases) {
      const golden::CaseOutcome o = golden::check_case(c, renderer.draw(run, c), golden_dir);
      if (o.status == golden::CaseStatus::kMissing) {
        ++missing;
        continue;
      }
      GoldenFrame f;
      f.step = c.step;
      f.pass = o.status == golden::CaseStatus::kPass;
      if (o.diff) {
        f.mismatched = o.diff->mismatched;
        f.budget = o.diff->budget;
      }
      if (!f.pass) {
        ++failed;
        f.baseline = rel(o.baseline_copy);
        f.actual = rel(o.actual_file);
        f.diff = rel(o.diff_file);
      } else {
        ++passed;
      }
      f.label = fmt::format("{} step {}", c.backend, c.step);
      f.message = o.message;
      out.frames.push_back(std::move(f));
    }
    if (failed > 0) {
      out.status = golden::CaseStatus::kFail;
    } else if (missing > 0) {
      out.status = golden::CaseStatus::kMissing;
    } else {
      out.status = golden::CaseStatus::kPass;
    }
    out.note = fmt::format("{} of {} frames pass", passed, cases.size());
    if (missing > 0)
      out.note += fmt::format(", {} without a baseline (dvp golden update)", missing);
    return out;
  };
}

GoldenInputs manifest_golden_inputs(const fs::path& manifest_file) {
  const golden::Manifest manifest = golden::load_manifest(manifest_file);
  const std::string text = read_whole_file(manifest_file, "golden manifest");
  return [manifest, text](const fs::path& scenario_file) {
    std::string out = "manifest " + digest_hex(text) + "\n";
    for (const auto& c : manifest.cases_for_file(scenario_file)) {
      const std::string digest = file_digest_hex(c.baseline);
      out +=
          fmt::format("{} {}\n", c.baseline.generic_string(), digest.empty() ? "missing" : digest);
    }
    return out;
  };
}

}  // namespace dvp::pipeline
