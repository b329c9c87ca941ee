// golden/src/check.cpp: check and update over a manifest in a temporary folder, with
// synthetic frames standing in for the renderer.
#include "dvp/golden/check.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <map>

#include "dvp/image/png.hpp"
#include "dvp/reports/html.hpp"
#include "png_fixtures.hpp"

namespace dvp::golden {
namespace {

using dvp::test::TempDir;
using image::Image;

namespace fs = std::filesystem;

// A picture that depends on the case and on a per-case "offset" the test can change:
// a dark bar whose position moves with the offset.
Image picture(int width, int height, int seed, int offset) {
  Image img(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      auto* p = img.pixel(x, y);
      const bool bar = x >= 10 + offset && x < 20 + offset && y >= 5 && y < 15;
      p[0] = bar ? 20 : static_cast<std::uint8_t>(200 + seed);
      p[1] = bar ? 20 : 220;
      p[2] = bar ? 20 : 240;
      p[3] = 255;
    }
  }
  return img;
}

class CheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_.path() / "scenarios");
    fs::create_directories(dir_.path() / "golden");
    dvp::test::write_bytes(dir_.path() / "scenarios" / "road.toml", "");
    dvp::test::write_bytes(dir_.path() / "scenarios" / "a&<b>.toml", "");
    dvp::test::write_bytes(dir_.path() / "golden" / "manifest.toml", R"(schema = "dvpsim.golden/1"
width_px = 64
height_px = 24
[backends.cairo]
threshold = 0.1
max_mismatched_pixels = 0
[backends.gl]
threshold = 0.1
max_mismatched_pixels = 25
[[entries]]
scenario = "road.toml"
steps = [0, 5]
backends = ["cairo", "gl"]
[[entries]]
scenario = "a&<b>.toml"
steps = [1]
backends = ["cairo"]
)");
    manifest_ = load_manifest(dir_.path() / "golden" / "manifest.toml");
    machine_ = {{"cairo", "1.16.0"}, {"font_sha256", "abc"}};
  }

  FrameSource frames() {
    return [this](const GoldenCase& c) {
      ++renders_;
      if (c.id == broken_) throw std::runtime_error("renderer exploded");
      return picture(manifest_.width_px, manifest_.height_px, c.step, offsets_[c.id]);
    };
  }

  UpdateReport bless(bool missing_only = false) {
    UpdateOptions o;
    o.missing_only = missing_only;
    o.machine_versions = machine_;
    return update(manifest_, manifest_.cases(), frames(), o);
  }

  CheckReport run_check(const fs::path& out = {}) {
    CheckOptions o;
    o.output_dir = out;
    o.machine_versions = machine_;
    return check(manifest_, manifest_.cases(), frames(), o);
  }

  TempDir dir_;
  Manifest manifest_;
  Versions machine_;
  std::map<std::string, int> offsets_;
  std::string broken_;
  int renders_ = 0;
};

TEST_F(CheckTest, MissingBaselinesFailThenUpdateCreatesThemAndCheckPasses) {
  CheckReport r = run_check();
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.count(CaseStatus::kMissing), 5);
  EXPECT_NE(failure_text(r.outcomes[0], r.version_differences)
                .find("dvp golden update --missing-only cairo/road/step-0000"),
            std::string::npos);

  const UpdateReport u = bless(true);
  EXPECT_EQ(u.changed.size(), 5u);
  EXPECT_TRUE(u.errors.empty());
  for (const auto& c : u.changed) {
    EXPECT_EQ(c.reason, "new");
    EXPECT_TRUE(fs::exists(c.baseline)) << c.baseline;
  }
  EXPECT_EQ(read_versions(manifest_.versions_file()), machine_);
  EXPECT_TRUE(fs::exists(manifest_.baselines_dir / "cairo" / "road" / "step-0005.png"));

  r = run_check();
  EXPECT_TRUE(r.passed()) << r.summary();
  EXPECT_EQ(r.summary(), "5 cases: 5 passed, 0 failed, 0 missing, 0 errors");
  EXPECT_TRUE(r.version_differences.empty());
}

TEST_F(CheckTest, ChangedFrameFailsWithFilesHtmlAndVersionNote) {
  bless();
  offsets_["cairo/road/step-0005"] = 1;  // bar moved by one pixel: 20 pixels change
  offsets_["gl/road/step-0005"] = 1;     // the same change is within gl's budget of 25
  machine_["cairo"] = "1.18.0";
  const fs::path out = dir_.path() / "out";
  const CheckReport r = run_check(out);
  EXPECT_EQ(r.count(CaseStatus::kFail), 1);
  EXPECT_EQ(r.count(CaseStatus::kPass), 4);
  const CaseOutcome* failed = nullptr;
  for (const auto& o : r.outcomes) {
    if (o.status == CaseStatus::kFail) failed = &o;
  }
  ASSERT_NE(failed, nullptr);
  EXPECT_EQ(failed->golden_case.id, "cairo/road/step-0005");
  ASSERT_TRUE(failed->diff.has_value());
  EXPECT_EQ(failed->diff->mismatched, 20);
  EXPECT_TRUE(fs::exists(failed->actual_file));
  EXPECT_TRUE(fs::exists(failed->diff_file));
  EXPECT_TRUE(fs::exists(failed->baseline_copy));
  EXPECT_EQ(image::read_png(failed->actual_file), picture(64, 24, 5, 1));
  // The diff image paints the 20 mismatches red.
  const Image diff = image::read_png(failed->diff_file);
  int red = 0;
  for (std::size_t i = 0; i < diff.rgba.size(); i += 4)
    red += diff.rgba[i] == 255 && diff.rgba[i + 1] == 0 ? 1 : 0;
  EXPECT_EQ(red, 20);

  const std::string text = failure_text(*failed, r.version_differences);
  EXPECT_NE(text.find(failed->actual_file.string()), std::string::npos) << text;
  EXPECT_NE(text.find(failed->diff_file.string()), std::string::npos) << text;
  EXPECT_NE(text.find("dvp golden update cairo/road/step-0005"), std::string::npos) << text;
  EXPECT_NE(text.find("cairo: baselines drawn with 1.16.0, this machine has 1.18.0"),
            std::string::npos)
      << text;
  // Mesa and the GL provider do not draw Cairo frames: a Cairo case does not blame them.
  const std::vector<std::string> with_gl = {
      "gl_provider: not recorded for the baselines, this machine has egl",
      "mesa: baselines drawn with 22.3.6, this machine has 23.0.0",
      "freetype: baselines drawn with 2.12.1, this machine has 2.13.0"};
  const std::string cairo_text = failure_text(*failed, with_gl);
  EXPECT_EQ(cairo_text.find("gl_provider"), std::string::npos) << cairo_text;
  EXPECT_EQ(cairo_text.find("mesa"), std::string::npos) << cairo_text;
  EXPECT_NE(cairo_text.find("freetype: baselines drawn with 2.12.1"), std::string::npos)
      << cairo_text;
  EXPECT_EQ(differences_for_backend(with_gl, "gl"), with_gl);

  reports::write_golden_page(r, manifest_, out);  // the page of these verdicts
  const std::string html = dvp::test::read_bytes(out / "golden.html");
  EXPECT_NE(html.find("cairo/road/step-0005-actual.png"), std::string::npos);
  EXPECT_NE(html.find("cairo/road/step-0005-diff.png"), std::string::npos);
  EXPECT_NE(html.find("cairo/road/step-0005-baseline.png"), std::string::npos);
  EXPECT_NE(html.find("1 failed"), std::string::npos);
  // The scenario named a&<b> appears only escaped.
  EXPECT_NE(html.find("cairo/a&amp;&lt;b&gt;/step-0001"), std::string::npos);
  EXPECT_EQ(html.find("a&<b>"), std::string::npos);
  EXPECT_NE(html.find("1.18.0"), std::string::npos);
}

TEST_F(CheckTest, SizeChangeAndRenderErrorFailOnlyTheirCase) {
  bless();
  broken_ = "gl/road/step-0000";
  dvp::image::write_png(picture(32, 24, 0, 0),
                        manifest_.baselines_dir / "cairo" / "road" / "step-0000.png");
  const CheckReport r = run_check();
  EXPECT_EQ(r.count(CaseStatus::kPass), 3);
  EXPECT_EQ(r.count(CaseStatus::kFail), 1);
  EXPECT_EQ(r.count(CaseStatus::kError), 1);
  EXPECT_NE(r.outcomes[0].message.find("actual 64x24, baseline 32x24"), std::string::npos)
      << r.outcomes[0].message;
  EXPECT_NE(r.outcomes[2].message.find("renderer exploded"), std::string::npos)
      << r.outcomes[2].message;
}

TEST_F(CheckTest, CorruptBaselineIsAnErrorNotACrash) {
  bless();
  const auto file = manifest_.baselines_dir / "gl" / "road" / "step-0005.png";
  const std::string bytes = dvp::test::read_bytes(file);
  dvp::test::write_bytes(file, bytes.substr(0, bytes.size() / 2));
  const CheckReport r = run_check();
  EXPECT_EQ(r.count(CaseStatus::kError), 1);
  EXPECT_NE(r.outcomes[3].message.find("truncated"), std::string::npos) << r.outcomes[3].message;
  // update replaces the unreadable baseline.
  const UpdateReport u = bless();
  ASSERT_EQ(u.changed.size(), 1u);
  EXPECT_NE(u.changed[0].reason.find("unreadable"), std::string::npos);
  EXPECT_TRUE(run_check().passed());
}

TEST_F(CheckTest, UpdateRewritesOnlyFailingBaselinesAndNeverTouchesTheOthers) {
  bless();
  std::map<std::string, fs::file_time_type> before;
  std::map<std::string, std::string> bytes_before;
  for (const auto& c : manifest_.cases()) {
    before[c.id] = fs::last_write_time(c.baseline);
    bytes_before[c.id] = dvp::test::read_bytes(c.baseline);
  }
  offsets_["cairo/road/step-0000"] = 3;  // fails cairo's budget
  offsets_["gl/road/step-0000"] = 1;     // within gl's budget: must stay as it is

  UpdateReport missing_only = bless(true);
  EXPECT_TRUE(missing_only.changed.empty()) << "--missing-only rewrote an existing baseline";
  EXPECT_EQ(missing_only.unchanged.size(), 5u);

  const UpdateReport u = bless();
  ASSERT_EQ(u.changed.size(), 1u);
  EXPECT_EQ(u.changed[0].id, "cairo/road/step-0000");
  EXPECT_NE(u.changed[0].reason.find("changed: 60 mismatched pixels"), std::string::npos)
      << u.changed[0].reason;
  EXPECT_EQ(u.unchanged.size(), 4u);
  for (const auto& c : manifest_.cases()) {
    if (c.id == "cairo/road/step-0000") {
      EXPECT_EQ(image::read_png(c.baseline), picture(64, 24, 0, 3));
      continue;
    }
    EXPECT_EQ(fs::last_write_time(c.baseline), before[c.id]) << c.id << " was touched";
    EXPECT_EQ(dvp::test::read_bytes(c.baseline), bytes_before[c.id]) << c.id << " was rewritten";
  }
  EXPECT_TRUE(run_check().passed());
}

// A target that cannot be a baseline (a folder, a FIFO) is refused before any baseline
// is written: the ones earlier in the manifest that would change stay as they were.
TEST_F(CheckTest, UpdateChecksEveryTargetBeforeWritingAny) {
  bless();
  const auto cases = manifest_.cases();
  ASSERT_GE(cases.size(), 2u);
  const fs::path first = cases.front().baseline, last = cases.back().baseline;
  const std::string first_bytes = dvp::test::read_bytes(first);
  offsets_[cases.front().id] = 3;  // fails its budget: would be rewritten
  fs::remove(last);
  fs::create_directories(last);
  try {
    bless();
    ADD_FAILURE() << "a folder as a baseline was not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), last.string() + ": cannot write: is a folder");
  }
  EXPECT_EQ(dvp::test::read_bytes(first), first_bytes);
  fs::remove(last);
  ASSERT_EQ(::mkfifo(last.c_str(), 0644), 0);
  try {
    bless();
    ADD_FAILURE() << "a FIFO as a baseline was not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), last.string() + ": cannot write: is not a regular file");
  }
  EXPECT_EQ(dvp::test::read_bytes(first), first_bytes);
  // A file where the baseline's folder must be.
  fs::remove(last);
  fs::remove_all(last.parent_path());
  dvp::test::write_bytes(last.parent_path(), "");
  try {
    bless();
    ADD_FAILURE() << "a file as a baseline folder was not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), last.string() + ": cannot write: '" +
                                         last.parent_path().string() + "' is not a folder");
  }
  EXPECT_EQ(dvp::test::read_bytes(first), first_bytes);
}

TEST_F(CheckTest, UpdateReportsRenderErrorsAndWritesNothingForThem) {
  broken_ = "cairo/road/step-0005";
  const UpdateReport u = bless();
  EXPECT_EQ(u.changed.size(), 4u);
  ASSERT_EQ(u.errors.size(), 1u);
  EXPECT_NE(u.errors[0].find("cairo/road/step-0005"), std::string::npos);
  EXPECT_FALSE(fs::exists(manifest_.baselines_dir / "cairo" / "road" / "step-0005.png"));
}

}  // namespace
}  // namespace dvp::golden
