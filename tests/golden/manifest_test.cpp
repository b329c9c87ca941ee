// golden/src/manifest.cpp: loading, case expansion, selection, and one-line errors.
#include "dvp/golden/manifest.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "png_fixtures.hpp"

namespace dvp::golden {
namespace {

using dvp::test::TempDir;

class ManifestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_.path() / "scenarios");
    std::filesystem::create_directories(dir_.path() / "golden");
    dvp::test::write_bytes(dir_.path() / "scenarios" / "one.toml", "name = \"one\"\n");
    dvp::test::write_bytes(dir_.path() / "scenarios" / "two.toml", "name = \"two\"\n");
  }
  std::filesystem::path write(const std::string& text) {
    const auto file = dir_.path() / "golden" / "manifest.toml";
    dvp::test::write_bytes(file, text);
    return file;
  }
  std::string error_of(const std::string& text) {
    try {
      (void)load_manifest(write(text));
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return {};
  }
  TempDir dir_;
};

const char* kGood = R"(schema = "dvpsim.golden/1"
width_px = 320
height_px = 120
[backends.cairo]
threshold = 0.1
max_mismatched_pixels = 0
[backends.gl]
threshold = 0.2
include_aa = true
max_mismatched_fraction = 0.01
[[entries]]
scenario = "one.toml"
steps = [0, 7]
backends = ["cairo", "gl"]
[[entries]]
scenario = "two.toml"
steps = [123]
backends = ["gl"]
[[entries]]
scenario = "two.toml"
figures = [3]
backends = ["cairo"]
)";

TEST_F(ManifestTest, ExpandsEntriesIntoCasesWithIdsAndBaselinePaths) {
  const Manifest m = load_manifest(write(kGood));
  EXPECT_EQ(m.width_px, 320);
  EXPECT_EQ(m.height_px, 120);
  const auto cases = m.cases();
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[5].id, "cairo/two/figure-3");
  EXPECT_EQ(cases[5].figure, 3);
  EXPECT_EQ(cases[5].baseline.filename(), "figure-3.png");
  EXPECT_EQ(cases[0].id, "cairo/one/step-0000");
  EXPECT_EQ(cases[1].id, "cairo/one/step-0007");
  EXPECT_EQ(cases[2].id, "gl/one/step-0000");
  EXPECT_EQ(cases[4].id, "gl/two/step-0123");
  EXPECT_EQ(
      cases[4].baseline,
      (dir_.path() / "golden" / "baselines" / "gl" / "two" / "step-0123.png").lexically_normal());
  EXPECT_EQ(cases[4].scenario_file, (dir_.path() / "scenarios" / "two.toml").lexically_normal());
  EXPECT_EQ(cases[0].tolerance.max_mismatched_pixels, 0);
  EXPECT_TRUE(cases[2].tolerance.include_aa);
  EXPECT_DOUBLE_EQ(*cases[2].tolerance.max_mismatched_fraction, 0.01);
  EXPECT_EQ(m.versions_file(),
            (dir_.path() / "golden" / "baselines" / "VERSIONS").lexically_normal());
}

TEST_F(ManifestTest, SelectsByIdPrefixOrScenario) {
  const Manifest m = load_manifest(write(kGood));
  EXPECT_EQ(m.select({}).size(), 6u);
  EXPECT_EQ(m.select({"cairo"}).size(), 3u);
  EXPECT_EQ(m.select({"gl/one"}).size(), 2u);
  EXPECT_EQ(m.select({"two"}).size(), 2u);
  EXPECT_EQ(m.select({"gl/one/step-0007", "gl"}).size(), 3u);  // no duplicates
  EXPECT_THROW((void)m.select({"cai"}), InputError);           // not a whole path element
  EXPECT_THROW((void)m.select({"nothing"}), InputError);
}

TEST_F(ManifestTest, ErrorsNameTheFileLineAndProblem) {
  const std::string base = "schema = \"dvpsim.golden/1\"\n[backends.cairo]\nthreshold = 0.1\n";
  auto expect = [&](const std::string& text, const std::string& needle) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("manifest.toml"), std::string::npos) << e;
    EXPECT_NE(e.find(needle), std::string::npos) << "expected '" << needle << "' in: " << e;
  };
  expect(base + "[[entries]]\nscenario = \"one.toml\"\nsteps = [0]\nbackends = [\"gl\"]\n",
         "no [backends.gl]");
  expect(base + "[[entries]]\nscenario = \"nope.toml\"\nsteps = [0]\nbackends = [\"cairo\"]\n",
         "not found");
  expect(base + "[[entries]]\nscenario = \"one.toml\"\nsteps = [-1]\nbackends = [\"cairo\"]\n",
         "step must be");
  expect(base + "[[entries]]\nscenario = \"one.toml\"\nsteps = []\nbackends = [\"cairo\"]\n",
         "non-empty");
  expect(base + "[[entries]]\nscenario = \"one.toml\"\nbackends = [\"cairo\"]\n",
         "'steps' and/or 'figures'");
  expect(base + "[[entries]]\nscenario = \"one.toml\"\nfigures = [0]\nbackends = [\"cairo\"]\n",
         "figure number");
  expect(base + "[[entries]]\nscenario = \"one.toml\"\nsteps = [1, 1]\nbackends = [\"cairo\"]\n",
         "listed twice");
  expect(base + "[[entries]]\nscenario = \"one.toml\"\nstep = [1]\nbackends = [\"cairo\"]\n",
         "unknown key 'step'");
  expect(base + "[backends.vulkan]\nthreshold = 0.1\n[[entries]]\n", "unknown backend 'vulkan'");
  expect("schema = \"dvpsim.golden/1\"\n[backends.cairo]\nthreshold = 3\n[[entries]]\n",
         "threshold 3");
  expect("schema = \"other\"\n", "unsupported schema");
  expect("schema = \"dvpsim.golden/1\"\nwidth_px = \"big\"\n", "must be an integer");
  const std::string syntax = error_of(base + "[[entries]\n");
  EXPECT_NE(syntax.find("manifest.toml:4:"), std::string::npos) << syntax;
  EXPECT_THROW((void)load_manifest(dir_.path() / "absent.toml"), InputError);
}

TEST(Tolerance, DescribesItsBudget) {
  Tolerance t;
  t.max_mismatched_pixels = 0;
  EXPECT_EQ(t.describe(), "threshold 0.1, at most 0 mismatched pixels");
  t.max_mismatched_pixels.reset();
  t.max_mismatched_fraction = 0.002;
  t.threshold = 0.15;
  EXPECT_EQ(t.describe(), "threshold 0.15, at most 0.2% of pixels");
  EXPECT_EQ(t.compare_options().threshold, 0.15);
}

}  // namespace
}  // namespace dvp::golden
