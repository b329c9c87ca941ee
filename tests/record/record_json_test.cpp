#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "dvp/base/error.hpp"
#include "dvp/record/record.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::record {
namespace {

RunRecord small_run() {
  Scenario sc;
  sc.name = "round-trip";
  sc.title = "a \"quoted\" <title>";
  sc.duration_s = 0.12;
  sc.weights = default_weights();
  sc.view = View{-5, 40, -1, 8.5};
  sc.vehicles.push_back({{"M1", VehicleKind::kMev, 4.0, 1.8}, {0, 1.25, 0, 15, 0, 0}});
  sc.vehicles.push_back({{"H1", VehicleKind::kHdv, 4.0, 1.8}, {22, 1.25, 0, 0, 0, 0}});
  return sim::simulate(sc, {1});
}

std::string error_of(const std::string& text) {
  try {
    parse_run(text, "run.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordJson, RoundTripsExactly) {
  const auto r = small_run();
  const auto text = to_json_text(r);
  const auto back = parse_run(text, "run.json");
  EXPECT_EQ(back, r);
  EXPECT_EQ(to_json_text(back), text);
}

// The profile is written and read back; a record from before profiles existed (no
// "profile" key) ran the paper's planner and reads as such; another name is refused.
TEST(RecordJson, ProfileRoundTripsAndDefaultsToPaper) {
  auto r = small_run();
  r.scenario.profile = Profile::kSafe;
  EXPECT_EQ(parse_run(to_json_text(r), "run.json").scenario.profile, Profile::kSafe);
  auto j = nlohmann::json::parse(to_json_text(r));
  j["scenario"].erase("profile");
  EXPECT_EQ(parse_run(j.dump(), "run.json").scenario.profile, Profile::kPaper);
  j["scenario"]["profile"] = "fast";
  EXPECT_NE(error_of(j.dump()).find("/scenario/profile"), std::string::npos) << error_of(j.dump());
}

// Every setting that changes a run's result is in run.json: the scenario read back from
// the record equals the one simulated (Scenario's == covers every field, weights and
// [planner] included), and simulating it again gives the same record.
TEST(RecordJson, HoldsEveryResultChangingSetting) {
  Scenario sc = load_scenario(std::string(DVP_SOURCE_DIR) + "/scenarios/fig4_five_mevs.toml");
  sc.duration_s = 0.4;
  sc.planner.tolerance = 0.07;  // off the defaults, so a reader falling back to them is caught
  sc.weights.overlap_desired = 21.5;
  sc.seed = 99;
  sc.v2v = {2, 0.25, 7};  // a faulty link, off the paper's
  sc.planner.stickiness = 1.5;
  sc.planner.lane_priority = 2.0;
  sc.planner.noise = 0.05;
  sc.planner.safe_default_decel = 7.5;  // written only when on
  sc.planner.safe_default_ahead = 2;
  sc.planner.manoeuvre_starts = 1;  // the extensions, written only when on
  sc.weights.speed_deficit = 0.01;
  const RunRecord run = sim::simulate(sc, {1});
  const RunRecord back = parse_run(to_json_text(run), "run.json");
  EXPECT_EQ(back.scenario, sc);
  EXPECT_EQ(sim::simulate(back.scenario, {1}), run);
  // The lost broadcasts are in the record, by receiver (and so survive the round trip).
  std::size_t lost = 0;
  for (const auto& st : run.steps) {
    for (const auto& v : st.vehicles) lost += v.lost_by.size();
  }
  EXPECT_GT(lost, 0u);
}

// A record written before [v2v] existed has none: the paper's link. A lost_by naming a vehicle
// that is not an MEV of the scenario is refused.
TEST(RecordJson, V2vIsOptionalAndLostByNamesMevs) {
  auto j = nlohmann::json::parse(to_json_text(small_run()));
  j["scenario"].erase("v2v");
  EXPECT_EQ(parse_run(j.dump(), "run.json").scenario.v2v, V2v{});
  j["steps"][1]["vehicles"][0]["lost_by"] = {"H1"};
  EXPECT_NE(error_of(j.dump()).find("/steps/1/vehicles/0/lost_by/0: no MEV 'H1'"),
            std::string::npos)
      << error_of(j.dump());
}

// The safe default is written only when on, so the records of runs without it keep
// the bytes they had before it existed; absent, it reads as off; present, it is checked.
TEST(RecordJson, SafeDefaultIsWrittenOnlyWhenOn) {
  const auto text = to_json_text(small_run());
  EXPECT_EQ(text.find("safe_default"), std::string::npos);
  EXPECT_EQ(parse_run(text, "run.json").scenario.planner.safe_default_decel, 0.0);
  auto j = nlohmann::json::parse(text);
  j["scenario"]["planner"]["safe_default_decel"] = 8.0;
  j["scenario"]["planner"]["safe_default_ahead"] = 1;
  const RunRecord on = parse_run(j.dump(), "run.json");
  EXPECT_EQ(on.scenario.planner.safe_default_decel, 8.0);
  EXPECT_EQ(on.scenario.planner.safe_default_ahead, 1);
  EXPECT_NE(to_json_text(on).find("safe_default_ahead"), std::string::npos);
  EXPECT_EQ(parse_run(to_json_text(on), "run.json"), on);
  j["scenario"]["planner"]["safe_default_decel"] = 21.0;
  EXPECT_NE(error_of(j.dump()).find("safe_default_decel"), std::string::npos) << error_of(j.dump());
}

// The planner extensions likewise: absent, off; present, checked.
TEST(RecordJson, ExtensionsAreWrittenOnlyWhenOn) {
  const auto text = to_json_text(small_run());
  EXPECT_EQ(text.find("speed_deficit"), std::string::npos);
  EXPECT_EQ(text.find("manoeuvre_starts"), std::string::npos);
  auto j = nlohmann::json::parse(text);
  j["scenario"]["weights"]["speed_deficit"] = 0.02;
  j["scenario"]["planner"]["manoeuvre_starts"] = 1;
  const RunRecord on = parse_run(j.dump(), "run.json");
  EXPECT_EQ(on.scenario.weights.speed_deficit, 0.02);
  EXPECT_EQ(on.scenario.planner.manoeuvre_starts, 1);
  EXPECT_EQ(parse_run(to_json_text(on), "run.json"), on);
  j["scenario"]["planner"]["manoeuvre_starts"] = 2;
  EXPECT_NE(error_of(j.dump()).find("manoeuvre_starts"), std::string::npos) << error_of(j.dump());
}

TEST(RecordJson, WritesAtomicallyAndReadsBack) {
  const auto dir = std::filesystem::temp_directory_path() / "dvp_record_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "run.json";
  write_run(small_run(), file);
  EXPECT_EQ(read_run(file), small_run());
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "run.json");
}

TEST(RecordJson, WrongSchema) {
  auto text = to_json_text(small_run());
  text.replace(text.find("dvpsim.run/1"), 12, "dvpsim.run/9");
  EXPECT_NE(error_of(text).find("expected \"dvpsim.run/1\""), std::string::npos);
}

TEST(RecordJson, TruncatedFile) {
  const auto text = to_json_text(small_run());
  EXPECT_NE(error_of(text.substr(0, text.size() / 2)).find("not valid JSON"), std::string::npos);
}

TEST(RecordJson, NonNumberNamesTheField) {
  auto text = to_json_text(small_run());
  const auto at = text.find("\"speed\":", text.find("\"steps\""));
  const auto end = text.find(',', at);
  text.replace(at, end - at, "\"speed\":null");
  EXPECT_NE(error_of(text).find("/steps/0/vehicles/0/speed: expected a number"), std::string::npos)
      << error_of(text);
}

// A record edited by hand or by a hostile tool is refused at load, with the JSON pointer
// of the first bad value, before any renderer sees it.
std::string edited(const std::function<void(nlohmann::json&)>& edit) {
  auto j = nlohmann::json::parse(to_json_text(small_run()));
  edit(j);
  return j.dump();
}

TEST(RecordJson, IntegersAreCheckedBeforeNarrowing) {
  EXPECT_EQ(error_of(edited([](auto& j) { j["scenario"]["road"]["lanes"] = 1000000000; })),
            "run.json: /scenario/road/lanes: expected an integer in 1..16, got 1000000000");
  EXPECT_NE(error_of(edited([](auto& j) {
              j["scenario"]["road"]["lanes"] = 4294967299;
            })).find("got 4294967299"),
            std::string::npos);
  EXPECT_NE(error_of(edited([](auto& j) { j["scenario"]["road"]["lanes"] = 0; })).find("got 0"),
            std::string::npos);
}

TEST(RecordJson, ValuesOutOfRangeNameTheirPointer) {
  EXPECT_EQ(error_of(edited([](auto& j) { j["steps"][1]["vehicles"][0]["x"] = 1e308; })),
            "run.json: /steps/1/vehicles/0/x: expected -100000..100000, got 1e+308");
  EXPECT_NE(error_of(edited([](auto& j) {
              j["scenario"]["weights"]["progress"] = -1;
            })).find("/scenario/weights/progress: expected 0..1000000000"),
            std::string::npos);
  EXPECT_NE(error_of(edited([](auto& j) {
              j["steps"][0]["vehicles"][0]["planned"]["points"][0][1] = 1e300;
            })).find("/steps/0/vehicles/0/planned/points/0: expected finite numbers"),
            std::string::npos);
  auto text = to_json_text(small_run());
  const auto at = text.find("\"x\": 0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 6, "\"x\": 1e400");
  EXPECT_EQ(error_of(text),
            "run.json: not a usable JSON document: number overflow parsing '1e400'");
}

TEST(RecordJson, StepsMustCountUpFromZero) {
  EXPECT_EQ(error_of(edited([](auto& j) { std::reverse(j["steps"].begin(), j["steps"].end()); })),
            "run.json: /steps/0/step: expected 0, got 3");
  EXPECT_EQ(error_of(edited([](auto& j) { j["steps"][1]["step"] = 0; })),
            "run.json: /steps/1/step: expected 1, got 0");
  EXPECT_NE(error_of(edited([](auto& j) {
              for (auto& s : j["steps"]) s["step"] = -5;
            })).find("/steps/0/step: expected an integer in 0.."),
            std::string::npos);
  EXPECT_EQ(error_of(edited([](auto& j) { j["steps"] = nlohmann::json::array(); })),
            "run.json: /steps: the run has no steps");
}

TEST(RecordJson, StepsHoldTheScenarioVehiclesInOrder) {
  EXPECT_NE(error_of(edited([](auto& j) {
              j["steps"][1]["vehicles"].erase(1);
            })).find("/steps/1/vehicles: expected the scenario's 2 vehicles, got 1"),
            std::string::npos);
  EXPECT_NE(error_of(edited([](auto& j) {
              std::swap(j["steps"][1]["vehicles"][0], j["steps"][1]["vehicles"][1]);
            })).find("/steps/1/vehicles/0/id: expected mev 'M1' (scenario order), got hdv 'H1'"),
            std::string::npos);
  EXPECT_NE(error_of(edited([](auto& j) {
              j["collisions"] =
                  nlohmann::json::array({{{"step", 1}, {"a", "M1"}, {"b", "ZZ"}, {"cost", 1.0}}});
            })).find("/collisions/0/b: no vehicle 'ZZ' in the scenario"),
            std::string::npos);
}

// A record is read a step at a time (record_json.cpp): what one step's tree, the rest
// of the document and the number of steps may hold is bounded, and a record past a
// bound is refused the moment it passes it.
TEST(RecordJson, WhatARecordMayHoldIsBounded) {
  EXPECT_EQ(error_of(edited([](auto& j) { j["steps"].push_back(j["steps"].back()); })),
            "run.json: /steps: more steps than the 4 the scenario's duration_s and dt_s make");
  EXPECT_EQ(
      error_of(edited(
          [&](auto& j) { j["steps"][1]["vehicles"][0]["extra"] = std::vector<int>(100000, 0); })),
      "run.json: /steps/1: more than 976 JSON values, more than a step of this scenario can hold");
  EXPECT_EQ(error_of(edited([](auto& j) { j["extra"] = std::vector<int>(1 << 20, 0); })),
            "run.json: /: more than 1048576 JSON values outside /steps and /collisions");
  EXPECT_EQ(error_of(edited([](auto& j) {
              j["collisions"] =
                  nlohmann::json::array({{{"step", 1}, {"a", "M1"}, {"b", "H1"}, {"cost", 1.0}},
                                         {{"step", 2}, {"a", "M1"}, {"b", "H1"}, {"cost", 1.0}}});
            })),
            "run.json: /collisions: more collisions than the 1 pairs of the scenario's vehicles");
  // Empty steps are found wrong at the first, and a syntax error still comes first.
  auto text = to_json_text(small_run());
  const auto at = text.find("\"steps\": [");
  const std::string empty = text.substr(0, at) + "\"steps\": [{}, {}, {}]}";
  EXPECT_EQ(error_of(empty), "run.json: /steps/0: missing field 'step'");
  EXPECT_EQ(error_of(empty.substr(0, empty.size() - 1)).rfind("run.json: not valid JSON (byte ", 0),
            0u);
  // Steps before the scenario (keys sorted by another tool) read the same.
  EXPECT_EQ(parse_run(nlohmann::json::parse(text).dump(), "run.json"), small_run());
}

// record_bytes_bound is what lets the loader promise that every record dvp writes it
// reads back: it must hold for every scenario, at the widest a record gets (ids that
// need escaping, every broadcast lost, collisions).
TEST(RecordJson, TheBytesBoundHoldsForEveryShippedScenarioAndAWideOne) {
  std::vector<std::filesystem::path> files;
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(DVP_SOURCE_DIR) / "scenarios")) {
    if (e.path().extension() == ".toml" && e.path().filename() != "weights.toml")
      files.push_back(e.path());
  }
  ASSERT_GE(files.size(), 7u);
  for (const auto& f : files) {
    const Scenario sc = load_scenario(f);
    const std::size_t bytes = to_json_text(sim::simulate(sc, {1})).size();
    EXPECT_GE(record_bytes_bound(sc), bytes) << f;
    EXPECT_LE(record_bytes_bound(sc), 4 * bytes) << f;  // and not far above it
  }
  LoadOptions wide;
  wide.overrides = {"v2v.loss=1", "v2v.timeout_steps=100", "v2v.latency_steps=1"};
  Scenario sc = load_scenario(
      std::filesystem::path(DVP_SOURCE_DIR) / "scenarios" / "fig5_race_symmetric.toml", wide);
  for (auto& v : sc.vehicles) v.spec.id = "\"quoted\\" + v.spec.id + "\"";
  const RunRecord r = sim::simulate(sc, {1});
  ASSERT_FALSE(r.collisions.empty());
  EXPECT_GE(record_bytes_bound(sc), to_json_text(r).size());
}

TEST(RecordJson, ControlCharactersInNamesAreRefused) {
  const auto e =
      error_of(edited([](auto& j) { j["scenario"]["vehicles"][0]["id"] = "M\x1b[31m1"; }));
  EXPECT_EQ(e, "run.json: /scenario/vehicles/0/id: must not contain control characters");
}

TEST(RecordJson, MissingFile) { EXPECT_THROW(read_run("/nonexistent/run.json"), InputError); }

}  // namespace
}  // namespace dvp::record
