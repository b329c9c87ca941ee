// The golden suite (ctest label `golden`): one test per golden/manifest.toml case. Each
// renders its frame as `dvp golden check` does and compares it with the baseline; on
// failure the message names the actual and diff files (under the build folder) and the
// command that re-blesses the baseline. A second test proves the suite can fail: a frame
// with one vehicle moved by 0.5 m must not pass.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "dvp/golden/check.hpp"
#include "dvp/golden/manifest.hpp"
#include "dvp/image/png.hpp"
#include "dvp/pipeline/golden_frames.hpp"
#include "png_fixtures.hpp"

namespace dvp::golden {
namespace {

namespace fs = std::filesystem;

// DVP_GOLDEN_MANIFEST in the environment points the suite at another manifest (e.g. a
// copy with baselines in a temporary folder).
const fs::path kManifest = std::getenv("DVP_GOLDEN_MANIFEST") != nullptr
                               ? fs::path(std::getenv("DVP_GOLDEN_MANIFEST"))
                               : fs::path(DVP_SOURCE_DIR) / "golden" / "manifest.toml";
const fs::path kOutput = fs::path(DVP_GOLDEN_OUTPUT_DIR);

// Loaded once; a manifest that does not load becomes one failing test, not a crash.
struct Suite {
  std::optional<Manifest> manifest;
  std::string error;
  std::unique_ptr<pipeline::CaseRenderer> renderer;
};

Suite& suite() {
  static Suite s = [] {
    Suite out;
    try {
      out.manifest = load_manifest(kManifest);
      out.renderer = std::make_unique<pipeline::CaseRenderer>(*out.manifest);
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    return out;
  }();
  return s;
}

std::vector<std::string> case_ids() {
  if (!suite().manifest) return {"manifest_error"};
  std::vector<std::string> ids;
  for (const auto& c : suite().manifest->cases()) ids.push_back(c.id);
  return ids;
}

const GoldenCase& case_with_id(const std::string& id) {
  static const std::vector<GoldenCase> all =
      suite().manifest ? suite().manifest->cases() : std::vector<GoldenCase>{};
  for (const auto& c : all) {
    if (c.id == id) return c;
  }
  throw std::logic_error("no golden case " + id);
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class GoldenCaseTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenCaseTest, MatchesBaseline) {
  ASSERT_TRUE(suite().manifest.has_value()) << kManifest.string() << ": " << suite().error;
  const GoldenCase& c = case_with_id(GetParam());
  const image::Image actual = (*suite().renderer)(c);
  const CaseOutcome outcome = check_case(c, actual, kOutput);
  if (outcome.status == CaseStatus::kPass) return;
  std::vector<std::string> versions;
  try {
    versions = version_differences(read_versions(suite().manifest->versions_file()),
                                   pipeline::machine_versions());
  } catch (const InputError& e) {
    versions.push_back(e.what());
  }
  FAIL() << failure_text(outcome, versions);
}

INSTANTIATE_TEST_SUITE_P(Manifest, GoldenCaseTest, ::testing::ValuesIn(case_ids()), test_name);

// Moving one vehicle by 0.5 m (about 8 px at the manifest's 800 px width) must fail the
// strictest tolerance in the manifest, against the unmodified frame drawn now and
// against the committed baseline when there is one.
TEST(GoldenSuiteCanFail, VehicleMovedHalfAMetreFailsTheCheck) {
  ASSERT_TRUE(suite().manifest.has_value()) << suite().error;
  const auto cases = suite().manifest->cases();
  ASSERT_FALSE(cases.empty()) << "the manifest lists no case";
  const GoldenCase& c = cases.front();
  pipeline::CaseRenderer& renderer = *suite().renderer;
  const record::RunRecord& run = renderer.run_for(c);
  record::RunRecord moved = run;
  ASSERT_LT(static_cast<std::size_t>(c.step), moved.steps.size());
  ASSERT_FALSE(moved.steps[static_cast<std::size_t>(c.step)].vehicles.empty());
  moved.steps[static_cast<std::size_t>(c.step)].vehicles.front().state.x += 0.5;

  const image::Image original = renderer.draw(run, c);
  const image::Image changed = renderer.draw(moved, c);

  dvp::test::TempDir dir;
  GoldenCase pinned = c;
  pinned.baseline = dir.path() / "baseline.png";
  image::write_png(original, pinned.baseline);
  EXPECT_EQ(check_case(pinned, original, {}).status, CaseStatus::kPass)
      << "the unmodified frame must pass";
  const CaseOutcome outcome = check_case(pinned, changed, dir.path() / "out");
  EXPECT_EQ(outcome.status, CaseStatus::kFail)
      << "a vehicle moved by 0.5 m passed: " << outcome.message;
  ASSERT_TRUE(outcome.diff.has_value());
  EXPECT_GT(outcome.diff->mismatched, 50);
  EXPECT_TRUE(fs::exists(outcome.diff_file));

  std::error_code ec;
  if (fs::exists(c.baseline, ec)) {
    EXPECT_NE(check_case(c, changed, {}).status, CaseStatus::kPass)
        << "the moved frame matches " << c.baseline;
  }
}

}  // namespace
}  // namespace dvp::golden
