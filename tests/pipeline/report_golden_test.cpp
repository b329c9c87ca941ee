// The report's golden check against a temporary manifest and baselines.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "dvp/golden/manifest.hpp"
#include "dvp/image/png.hpp"
#include "dvp/pipeline/golden_frames.hpp"
#include "dvp/pipeline/report.hpp"
#include "dvp/sim/simulator.hpp"

namespace fs = std::filesystem;
using namespace dvp;

namespace {

struct Fixture {
  fs::path dir;
  fs::path scenario;
  fs::path manifest;
  record::RunRecord run;
};

Fixture make_fixture() {
  Fixture f;
  f.dir = fs::temp_directory_path() / fmt::format("dvp-golden-report-{}", ::getpid());
  fs::remove_all(f.dir);
  fs::create_directories(f.dir / "scenarios");
  fs::copy_file(fs::path(DVP_SOURCE_DIR) / "tests/reports/data/browser_xss.toml",
                f.dir / "scenarios/s.toml");
  f.scenario = f.dir / "scenarios/s.toml";
  f.manifest = f.dir / "manifest.toml";
  std::ofstream(f.manifest) << R"(schema = "dvpsim.golden/1"
scenarios_dir = "scenarios"
baselines_dir = "baselines"
width_px = 160
height_px = 60
[backends.cairo]
threshold = 0.1
max_mismatched_pixels = 0
[[entries]]
scenario = "s.toml"
steps = [0, 5]
backends = ["cairo"]
)";
  f.run = sim::simulate(record::load_scenario(f.scenario));
  return f;
}

}  // namespace

TEST(GoldenCheck, MissingThenPassingThenFailingBaselines) {
  const Fixture f = make_fixture();
  const auto checker = pipeline::manifest_golden_checker(f.manifest);
  const fs::path assets = f.dir / "report" / "s";
  fs::create_directories(assets);

  auto missing = checker(f.run, f.scenario, assets, "s");
  EXPECT_EQ(missing.status, golden::CaseStatus::kMissing);
  EXPECT_NE(missing.note.find("2 without a baseline"), std::string::npos) << missing.note;

  // Bless the two frames as `dvp golden update` would (same renderer, same size).
  const golden::Manifest manifest = golden::load_manifest(f.manifest);
  pipeline::CaseRenderer renderer(manifest);
  for (const auto& c : manifest.cases()) {
    fs::create_directories(c.baseline.parent_path());
    image::write_png(renderer.draw(f.run, c), c.baseline);
  }
  auto pass = checker(f.run, f.scenario, assets, "s");
  EXPECT_EQ(pass.status, golden::CaseStatus::kPass) << pass.note;
  ASSERT_EQ(pass.frames.size(), 2u);
  EXPECT_TRUE(pass.frames[0].pass && pass.frames[1].pass);

  // Drift one baseline: that frame fails and gets baseline | actual | diff files.
  const auto cases = manifest.cases();
  image::Image drifted = image::read_png(cases[1].baseline);
  for (int y = 10; y < 30; ++y) {
    for (int x = 10; x < 40; ++x) {
      std::uint8_t* p = drifted.pixel(x, y);
      p[0] = p[1] = p[2] = 0;
    }
  }
  image::write_png(drifted, cases[1].baseline);
  auto fail = checker(f.run, f.scenario, assets, "s");
  EXPECT_EQ(fail.status, golden::CaseStatus::kFail);
  ASSERT_EQ(fail.frames.size(), 2u);
  EXPECT_TRUE(fail.frames[0].pass);
  const auto& bad = fail.frames[1];
  EXPECT_FALSE(bad.pass);
  EXPECT_EQ(bad.step, 5);
  EXPECT_GT(bad.mismatched, 0);
  for (const std::string& rel : {bad.baseline, bad.actual, bad.diff}) {
    ASSERT_FALSE(rel.empty());
    EXPECT_EQ(rel.rfind("s/golden/", 0), 0u) << rel;
    EXPECT_TRUE(fs::is_regular_file(f.dir / "report" / rel)) << rel;
  }

  // A scenario the manifest does not list.
  std::ofstream(f.dir / "other.toml") << "";
  auto unlisted = checker(f.run, f.dir / "other.toml", assets, "s");
  EXPECT_EQ(unlisted.status, golden::CaseStatus::kMissing);
  EXPECT_TRUE(unlisted.frames.empty());
  fs::remove_all(f.dir);
}
