// [[expect]] tables: read with the scenario loader's strict rules, refused with one line
// naming the file and the criterion, and carried by the run record both ways.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "dvp/base/error.hpp"
#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::record {
namespace {

const std::string kBase = R"(name = "ok"
duration_s = 0.2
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
lane = 0
x = 22
speed = 0
)";

const std::string kPasses = R"([[expect]]
kind = "passes"
paper = "II.A: M1 swerves round the obstacle"
vehicles = ["M1"]
obstacles = ["H1"]
)";

std::string error_of(const std::string& text) {
  try {
    parse_scenario_text(text, "s.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CriteriaLoad, ReadsEachTableInOrder) {
  const auto sc = parse_scenario_text(
      kBase + kPasses +
          "[[expect]]\nkind = \"trajectory\"\npaper = \"II.A\"\nvehicle = \"M1\"\n"
          "step = 1\nof = \"desired\"\nmeasure = \"dy\"\nmin = 1\n",
      "s.toml");
  ASSERT_EQ(sc.expect.size(), 2u);
  EXPECT_EQ(sc.expect[0].kind, "passes");
  EXPECT_EQ(sc.expect[0].paper, "II.A: M1 swerves round the obstacle");
  EXPECT_EQ(sc.expect[0].ids("vehicles"), std::vector<std::string>{"M1"});
  EXPECT_EQ(sc.expect[1].number("step"), 1.0);
  EXPECT_EQ(sc.expect[1].word("of"), "desired");
  EXPECT_EQ(sc.expect[1].ids("vehicle"), std::vector<std::string>{"M1"});
}

TEST(CriteriaLoad, NoTablesNoCriteria) {
  EXPECT_TRUE(parse_scenario_text(kBase, "s.toml").expect.empty());
}

TEST(CriteriaLoad, AnUnknownVehicleNamesTheFileAndTheCriterion) {
  const auto e = error_of(
      kBase + "[[expect]]\nkind = \"no_collision\"\npaper = \"x\"\nvehicles = [\"M1\"]\n" +
      "[[expect]]\nkind = \"passes\"\npaper = \"x\"\nvehicles = [\"M9\"]\nobstacles = [\"H1\"]\n");
  EXPECT_NE(e.find("s.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("[[expect]] 2 (passes): 'vehicles': no vehicle 'M9' in the scenario"),
            std::string::npos)
      << e;
}

TEST(CriteriaLoad, StrictKeysTypesAndValues) {
  const auto kind = [](const std::string& body) {
    return kBase + "[[expect]]\npaper = \"x\"\n" + body;
  };
  const std::pair<std::string, std::string> cases[] = {
      {kind("kind = \"teleports\"\n"), "unknown kind \"teleports\""},
      {kBase + "[[expect]]\npaper = \"x\"\n", "[[expect]] 1 needs a 'kind'"},
      {kind("kind = \"no_collision\"\nvehicle = \"M1\"\n"),
       "unknown key 'vehicle' in [[expect]] 1 (no_collision)"},
      {kind("kind = \"brakes_below\"\nvehicle = \"M1\"\nspeed_mps = nan\n"),
       "'speed_mps' must be finite"},
      {kind("kind = \"brakes_below\"\nvehicle = \"M1\"\nspeed_mps = \"1\"\n"),
       "'speed_mps' must be a number"},
      {kind("kind = \"brakes_below\"\nvehicle = \"M1\"\n"), "needs 'speed_mps'"},
      {kind("kind = \"brakes_below\"\nvehicle = \"M1\"\nspeed_mps = 1\never = 1\n"),
       "'ever' must be true or false"},
      {kind("kind = \"motion\"\nvehicle = \"M1\"\nmeasure = \"min_accel\"\n"),
       "needs 'min' or 'max'"},
      {kind("kind = \"motion\"\nvehicle = \"M1\"\nmeasure = \"top\"\nmin = 1\n"),
       "'measure' must be one of"},
      {kind("kind = \"motion\"\nvehicle = \"M1\"\nmeasure = \"min_speed\"\nmin = 2\nmax = 1\n"),
       "above 'max'"},
      {kind("kind = \"trajectory\"\nvehicle = \"H1\"\nstep = 0\nof = \"planned\"\nmeasure = "
            "\"dy\"\nmax = 1\n"),
       "'H1' is an HDV"},
      {kind("kind = \"trajectory\"\nvehicle = \"M1\"\nstep = -1\nof = \"planned\"\nmeasure = "
            "\"dy\"\nmax = 1\n"),
       "'step' must be an integer in 0..1e9"},
      {kind("kind = \"enters_lane\"\nvehicle = \"M1\"\nlane = 3\n"),
       "lane 3 is not on a 3-lane road"},
      {kind("kind = \"passes\"\nvehicles = \"M1\"\nobstacles = [\"H1\"]\n"),
       "'vehicles' must be a list"},
      {kind("kind = \"passes\"\nvehicles = []\nobstacles = [\"H1\"]\n"), "non-empty list"},
      {kBase + "[[expect]]\nkind = \"no_collision\"\n", "needs 'paper'"},
      {"expect = 3\n" + kBase, "'expect' must be an array of tables"},
  };
  for (const auto& [text, want] : cases) {
    const auto e = error_of(text);
    EXPECT_NE(e.find(want), std::string::npos) << "want: " << want << "\ngot: " << e;
    EXPECT_NE(e.find("s.toml"), std::string::npos) << e;
  }
}

TEST(CriteriaLoad, TheRecordCarriesTheCriteriaAndReadsThemBack) {
  const auto sc = parse_scenario_text(
      kBase + kPasses +
          "[[expect]]\nkind = \"enters_lane\"\npaper = \"IV.C.2\"\nvehicle = \"M1\"\n"
          "lane = 1\n[[expect]]\nkind = \"brakes_below\"\npaper = \"II.A Fig. 3\"\n"
          "vehicle = \"M1\"\nspeed_mps = 0.5\never = false\n",
      "s.toml");
  const auto run = sim::simulate(sc, {1});
  const auto text = to_json_text(run);
  EXPECT_NE(text.find("\"expect\""), std::string::npos);
  EXPECT_NE(text.find("\"lane\": 1\n"), std::string::npos) << "lanes are written as integers";
  const auto back = parse_run(text, "run.json");
  EXPECT_EQ(back.scenario.expect, sc.expect);
  EXPECT_EQ(to_json_text(back), text);
}

TEST(CriteriaLoad, RecordsWithoutCriteriaHaveNoExpectKey) {
  const auto run = sim::simulate(parse_scenario_text(kBase, "s.toml"), {1});
  EXPECT_EQ(to_json_text(run).find("expect"), std::string::npos);
}

TEST(CriteriaLoad, TheRecordReaderRefusesWhatTheLoaderRefuses) {
  const auto run = sim::simulate(parse_scenario_text(kBase + kPasses, "s.toml"), {1});
  auto j = nlohmann::json::parse(to_json_text(run));
  j["scenario"]["expect"][0]["vehicles"] = {"M7"};
  try {
    parse_run(j.dump(), "run.json");
    FAIL() << "accepted a criterion naming no vehicle of the scenario";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/scenario/expect/0: 'vehicles': no vehicle 'M7'"),
              std::string::npos)
        << e.what();
  }
  j["scenario"]["expect"][0]["vehicles"] = {{"M1", 2}};
  EXPECT_THROW(parse_run(j.dump(), "run.json"), InputError);
}

}  // namespace
}  // namespace dvp::record
