// JUnit XML and Markdown summaries for CI, on a hand-made golden report with one case of
// each status (and markup and a pipe in the message): counts, escaping, failing cases
// first, diff images inline only when they sit beside the Markdown file, and the XML
// valid against tests/reports/data/junit.xsd (xmllint, from libxml2-utils).
#include "dvp/reports/ci_summary.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace dvp::reports {
namespace {
namespace fs = std::filesystem;
using golden::CaseOutcome;
using golden::CaseStatus;

CaseOutcome outcome(const std::string& id, CaseStatus status, const std::string& message) {
  CaseOutcome o;
  o.golden_case.id = id;
  o.golden_case.backend = id.substr(0, id.find('/'));
  o.golden_case.baseline = "golden/baselines/" + id + ".png";
  o.status = status;
  o.message = message;
  return o;
}

golden::CheckReport mixed_report(const fs::path& dir) {
  golden::CheckReport r;
  CaseOutcome pass = outcome("cairo/fig1/step-0000", CaseStatus::kPass, "");
  pass.diff = golden::Diff{};
  pass.diff->budget = 5;
  r.outcomes.push_back(pass);
  CaseOutcome fail =
      outcome("gl/fig4/step-0033", CaseStatus::kFail, "37 mismatched > budget 5 <b>|x</b>");
  fail.diff = golden::Diff{};
  fail.diff->mismatched = 37;
  fail.diff->budget = 5;
  fail.actual_file = dir / "gl/fig4/step-0033.actual.png";
  fail.diff_file = dir / "gl/fig4/step-0033.diff.png";
  r.outcomes.push_back(fail);
  r.outcomes.push_back(outcome("cairo/fig2/step-0010", CaseStatus::kMissing, "no baseline"));
  r.outcomes.push_back(outcome("cairo/fig3/step-0020", CaseStatus::kError, "cannot read run"));
  r.version_differences.push_back("mesa 22.3.6 (baselines) vs 23.0");
  return r;
}

TEST(CiSummary, JunitCountsEscapesAndValidates) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("dvp-ci-summary-{}", ::getpid());
  fs::create_directories(dir);
  const std::string xml = golden_junit(mixed_report(dir));
  EXPECT_NE(
      xml.find("<testsuite name=\"golden\" tests=\"4\" failures=\"2\" errors=\"1\" skipped=\"0\">"),
      std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase classname=\"golden.cairo\" name=\"cairo/fig1/step-0000\"/>"),
            std::string::npos);
  EXPECT_NE(
      xml.find(
          "<failure message=\"37 mismatched &gt; budget 5 &lt;b&gt;|x&lt;/b&gt;\" type=\"FAIL\">"),
      std::string::npos)
      << xml;
  EXPECT_NE(xml.find("37 mismatched pixels, budget 5\nactual: " +
                     (dir / "gl/fig4/step-0033.actual.png").string()),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<error message=\"cannot read run\""), std::string::npos);
  EXPECT_NE(xml.find("version: mesa 22.3.6 (baselines) vs 23.0"), std::string::npos);
  EXPECT_EQ(xml.find("<b>"), std::string::npos);

  std::ofstream(dir / "junit.xml") << xml;
  std::ofstream(dir / "pass.xml") << golden_junit(
      golden::CheckReport{{mixed_report(dir).outcomes.front()}, {}});
  for (const char* file : {"junit.xml", "pass.xml"}) {
    const std::string cmd = fmt::format("xmllint --noout --schema '{}' '{}' 2>&1", DVP_JUNIT_XSD,
                                        (dir / file).string());
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  fs::remove_all(dir);
}

TEST(CiSummary, MarkdownFailingFirstWithInlineDiffs) {
  const fs::path dir = "/tmp/ci-md";
  const std::string md = golden_summary_markdown(mixed_report(dir), dir);
  EXPECT_EQ(
      md.rfind("### Golden images: FAILED\n\n4 cases: 1 passed, 1 failed, 1 missing, 1 errors", 0),
      0u)
      << md;
  const auto error = md.find("| `cairo/fig3/step-0020` | ERROR |");
  const auto fail =
      md.find("| `gl/fig4/step-0033` | FAIL | 37 mismatched > budget 5 <b>\\|x</b> |");
  const auto missing = md.find("| `cairo/fig2/step-0010` | MISSING |");
  const auto pass = md.find("| `cairo/fig1/step-0000` | pass | 0 mismatched pixels, budget 5 |");
  ASSERT_NE(error, std::string::npos) << md;
  ASSERT_NE(fail, std::string::npos) << md;
  ASSERT_NE(missing, std::string::npos) << md;
  ASSERT_NE(pass, std::string::npos) << md;
  EXPECT_LT(error, fail);
  EXPECT_LT(fail, missing);
  EXPECT_LT(missing, pass);
  EXPECT_NE(md.find("<img src=\"gl/fig4/step-0033.diff.png\" width=\"240\">"), std::string::npos)
      << md;
  // Elsewhere than beside the images: no broken inline picture.
  EXPECT_EQ(golden_summary_markdown(mixed_report(dir), "/elsewhere").find("<img"),
            std::string::npos);
}

TEST(CiSummary, SweepMarkdown) {
  SweepSummary s;
  s.name = "quick";
  s.runs = 20;
  VariantSummary v;
  v.variant = "a|b";
  v.runs = 10;
  v.mev_collision_runs = 2;
  v.collision_rate = 0.2;
  v.collision_interval = wilson_interval(2, 10);
  v.halting_cost_mean = 19.7;
  v.halting_cost_median = 15.75;
  s.variants.push_back(v);
  s.pairs.push_back({"a|b", "c", 1, 3, 1, 5});
  const std::string md = sweep_summary_markdown(s);
  EXPECT_NE(md.find("| a\\|b | 10 | 2/10 = 0.2000 [0.0567, 0.5098] | 19.7 | 15.75 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| a\\|b | c | 1 | 3 | 1 | 5 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace dvp::reports
