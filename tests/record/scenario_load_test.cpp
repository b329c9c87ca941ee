#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dvp/base/error.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::record {
namespace {

const char* kGood = R"(name = "ok"
duration_s = 1.0
[road]
lanes = 3
lane_width_m = 2.5
[[vehicles]]
id = "M1"
kind = "mev"
lane = 0
x = 0.0
speed = 15.0
[[vehicles]]
id = "H1"
kind = "hdv"
y = 1.25
x = 22
speed = 0
)";

class ScenarioLoad : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    const auto p =
        std::filesystem::temp_directory_path() /
        ("dvp_scenario_" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".toml");
    std::ofstream(p) << text;
    return p;
  }
  // Loads `text` and returns the error line ("" when it loads).
  std::string error_of(const std::string& text) {
    try {
      load_scenario(write(text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  static std::string replace(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  }
};

TEST(Road, LaneAtCountsFromLowestYAndClamps) {
  const Road road{3, 2.5};
  EXPECT_EQ(road.lane_at(0.1), 0);
  EXPECT_EQ(road.lane_at(2.49), 0);
  EXPECT_EQ(road.lane_at(2.51), 1);
  EXPECT_EQ(road.lane_at(7.4), 2);
  EXPECT_EQ(road.lane_at(-1.0), 0);
  EXPECT_EQ(road.lane_at(9.0), 2);
}

TEST_F(ScenarioLoad, GoodFileResolvesLanesAndDefaults) {
  const auto sc = load_scenario(write(kGood));
  EXPECT_EQ(sc.name, "ok");
  ASSERT_EQ(sc.vehicles.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.vehicles[0].initial.y, 1.25);
  EXPECT_EQ(sc.vehicles[1].spec.kind, VehicleKind::kHdv);
  EXPECT_DOUBLE_EQ(sc.vehicles[0].spec.length_m, 4.0);
  // A file that names no profile gets the safe one over the defaults (profile.hpp).
  EXPECT_EQ(sc.profile, Profile::kSafe);
  Weights weights = default_weights();
  PlannerSettings planner = default_planner();
  apply_profile(Profile::kSafe, weights, planner);
  EXPECT_EQ(sc.weights, weights);
  EXPECT_EQ(sc.planner, planner);
  EXPECT_EQ(sc.steps(), 25);
}

TEST_F(ScenarioLoad, WeightOverridesApplyToSingleKeys) {
  const auto sc = load_scenario(write(kGood));
  const auto over =
      load_scenario(write(replace(kGood, "[road]", "[weights]\ncollision_hdv = 0.0\n[road]")));
  EXPECT_EQ(over.weights.collision_hdv, 0.0);
  EXPECT_EQ(over.weights.overlap_hdv, sc.weights.overlap_hdv);
}

// The [v2v] table: the paper's link by default; each key checked.
TEST_F(ScenarioLoad, V2vTableDefaultsToThePapersLinkAndIsChecked) {
  EXPECT_EQ(load_scenario(write(kGood)).v2v, (V2v{1, 0.0, 10}));
  const auto sc = load_scenario(write(
      replace(kGood, "[road]", "[v2v]\nlatency_steps = 3\nloss = 0.2\ntimeout_steps = 5\n[road]")));
  EXPECT_EQ(sc.v2v, (V2v{3, 0.2, 5}));
  EXPECT_NE(error_of(replace(kGood, "[road]", "[v2v]\nloss = 1.5\n[road]"))
                .find("'loss' must be in 0..1"),
            std::string::npos);
  EXPECT_NE(
      error_of(replace(kGood, "[road]", "[v2v]\nlatency_steps = 0\n[road]")).find("latency_steps"),
      std::string::npos);
  EXPECT_NE(
      error_of(replace(kGood, "[road]", "[v2v]\nlatency_steps = 4\ntimeout_steps = 3\n[road]"))
          .find("timeout_steps 3 is below latency_steps 4"),
      std::string::npos);
  EXPECT_NE(
      error_of(replace(kGood, "[road]", "[v2v]\nlos = 0.1\n[road]")).find("unknown key 'los'"),
      std::string::npos);
}

TEST_F(ScenarioLoad, MissingFile) {
  try {
    load_scenario("/nonexistent/nope.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/nope.toml"), std::string::npos);
  }
}

TEST_F(ScenarioLoad, SyntaxErrorNamesLineAndColumn) {
  const auto e = error_of(replace(kGood, "lanes = 3", "lanes = = 3"));
  EXPECT_NE(e.find(".toml:4:"), std::string::npos) << e;
}

TEST_F(ScenarioLoad, UnknownKeyIsAnError) {
  EXPECT_NE(error_of(replace(kGood, "speed = 15.0", "sped = 15.0")).find("unknown key 'sped'"),
            std::string::npos);
  EXPECT_NE(
      error_of(replace(kGood, "lanes = 3", "lanes = 3\nlane_widht_m = 2")).find("unknown key"),
      std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "[road]", "[weights]\ncolision_hdv = 1\n[road]"))
                .find("unknown weight"),
            std::string::npos);
}

TEST_F(ScenarioLoad, WrongType) {
  EXPECT_NE(error_of(replace(kGood, "x = 0.0", "x = \"zero\"")).find("'x' must be a number"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "lanes = 3", "lanes = 3.5")).find("'lanes' must be an integer"),
            std::string::npos);
}

TEST_F(ScenarioLoad, NanAndInfinity) {
  EXPECT_NE(error_of(replace(kGood, "speed = 15.0", "speed = nan")).find("finite"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "x = 0.0", "x = inf")).find("finite"), std::string::npos);
}

TEST_F(ScenarioLoad, NonPositiveSizes) {
  EXPECT_NE(error_of(replace(kGood, "x = 0.0", "x = 0.0\nlength_m = 0"))
                .find("'length_m' must be in 0.5..30 m, got 0"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "x = 0.0", "x = 0.0\nwidth_m = -1"))
                .find("'width_m' must be in 0.3..5 m, got -1"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "lane_width_m = 2.5", "lane_width_m = 0"))
                .find("'lane_width_m' must be in 1..10 m"),
            std::string::npos);
}

TEST_F(ScenarioLoad, ZeroLanes) {
  EXPECT_NE(error_of(replace(kGood, "lanes = 3", "lanes = 0"))
                .find("'lanes' must be an integer in 1..16, got 0"),
            std::string::npos);
}

TEST_F(ScenarioLoad, VehicleOffTheRoad) {
  EXPECT_NE(error_of(replace(kGood, "y = 1.25", "y = 7.0")).find("off the road"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "lane = 0", "lane = 3")).find("not on a 3-lane road"),
            std::string::npos);
}

TEST_F(ScenarioLoad, VehiclesOverlappingAtStart) {
  EXPECT_NE(error_of(replace(kGood, "x = 22", "x = 3")).find("'M1' and 'H1' overlap at t = 0"),
            std::string::npos);
}

TEST_F(ScenarioLoad, DuplicateIds) {
  EXPECT_NE(
      error_of(replace(kGood, "id = \"H1\"", "id = \"M1\"")).find("duplicate vehicle id 'M1'"),
      std::string::npos);
}

TEST_F(ScenarioLoad, MissingRequiredFields) {
  EXPECT_NE(error_of(replace(kGood, "name = \"ok\"", "")).find("missing 'name'"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "lane = 0\n", "")).find("exactly one of 'lane' or 'y'"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGood, "kind = \"mev\"", "kind = \"car\"")).find("\"mev\" or \"hdv\""),
            std::string::npos);
}

}  // namespace
}  // namespace dvp::record
