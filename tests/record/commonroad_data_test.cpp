// The committed public CommonRoad scenarios (tests/data/commonroad/, PROVENANCE there):
// each imports, its scenario file is what the importer writes today, and replayed as
// recorded (every car on its track, no MEV) no two recorded cars collide.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "dvp/record/commonroad.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::record {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const fs::path kData = fs::path(DVP_SOURCE_DIR) / "tests" / "data" / "commonroad";

TEST(CommonRoadData, EveryFileImportsAndItsRecordingIsCollisionFree) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(kData)) {
    if (e.path().extension() != ".xml") continue;
    ++files;
    SCOPED_TRACE(e.path().string());
    const std::string where = "tests/data/commonroad/" + e.path().filename().string();
    const auto im = import_commonroad(read(e.path()), where, {});
    fs::path toml = e.path();
    toml.replace_extension(".toml");
    EXPECT_EQ(read(toml), im.toml_text) << "re-import with `dvp import commonroad " << where
                                        << " -o " << toml.filename().string() << "`";
    const auto recorded =
        import_commonroad(read(e.path()), where, {"", "none", std::nullopt}).scenario;
    EXPECT_GT(recorded.vehicles.size(), 5u);
    const RunRecord run = sim::simulate(recorded, {1});
    EXPECT_TRUE(run.collisions.empty())
        << run.collisions.size() << " collisions, the first "
        << (run.collisions.empty() ? "" : run.collisions[0].a + "-" + run.collisions[0].b);
  }
  EXPECT_GE(files, 2);
}

}  // namespace
}  // namespace dvp::record
