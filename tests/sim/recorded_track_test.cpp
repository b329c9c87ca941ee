// Recorded tracks: an HDV that replays one, how scenario files and run records carry it,
// and the bad tracks the loader refuses.
#include "dvp/record/recorded_track.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "dvp/base/error.hpp"
#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/sim/simulator.hpp"
#include "trajectory.hpp"

namespace dvp::sim {
namespace {

RecordedTrack three_samples() {
  return {{{0.0, 0.0, 1.25, 0.0, 10.0}, {0.1, 1.0, 1.35, 0.1, 10.0}, {0.2, 2.0, 1.5, 0.0, 12.0}}};
}

TEST(RecordedTrack, SampleTimesGiveTheSamples) {
  const auto t = three_samples();
  for (const auto& p : t.samples) {
    const VehicleState s = state_on_track(t, p.t_s);
    EXPECT_EQ(s.x, p.x);
    EXPECT_EQ(s.y, p.y);
    EXPECT_EQ(s.heading, p.heading);
    EXPECT_EQ(s.speed, p.speed);
  }
  // A clock summed in floating point lands on a sample all the same.
  EXPECT_EQ(state_on_track(t, 0.1 + 1e-12).x, 1.0);
  EXPECT_EQ(state_on_track(t, 3 * 0.1 / 3 * 2).x, 2.0);
}

TEST(RecordedTrack, InterpolatesBetweenSamplesAndMeasuresRates) {
  const auto t = three_samples();
  const VehicleState s = state_on_track(t, 0.15);
  EXPECT_NEAR(s.x, 1.5, 1e-12);
  EXPECT_NEAR(s.y, 1.425, 1e-12);
  EXPECT_NEAR(s.heading, 0.05, 1e-12);
  EXPECT_NEAR(s.speed, 11.0, 1e-12);
  EXPECT_NEAR(s.accel, 20.0, 1e-9);     // (12 - 10) / 0.1
  EXPECT_NEAR(s.yaw_rate, -1.0, 1e-9);  // (0 - 0.1) / 0.1
}

TEST(RecordedTrack, AfterItsEndKeepsLastSpeedAndHeading) {
  RecordedTrack t{{{0.0, 0.0, 0.0, 0.0, 10.0}, {1.0, 10.0, 0.0, std::numbers::pi / 2, 4.0}}};
  const VehicleState s = state_on_track(t, 3.0);
  EXPECT_NEAR(s.x, 10.0, 1e-9);
  EXPECT_NEAR(s.y, 8.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.heading, std::numbers::pi / 2);
  EXPECT_EQ(s.speed, 4.0);
  EXPECT_EQ(s.accel, 0.0);
  EXPECT_EQ(s.yaw_rate, 0.0);
}

TEST(RecordedTrack, HeadingTurnsTheShortWayRound) {
  RecordedTrack t{{{0.0, 0.0, 0.0, 3.1, 1.0}, {1.0, 0.0, 0.0, -3.1, 1.0}}};
  const double h = state_on_track(t, 0.5).heading;
  EXPECT_NEAR(std::remainder(h - std::numbers::pi, 2 * std::numbers::pi), 0.0, 1e-9);
}

TEST(RecordedTrack, ProblemsNameTheSample) {
  std::size_t at = 0;
  auto t = three_samples();
  EXPECT_EQ(track_problem(t, at), "");
  t.samples[2].t_s = 0.1;
  EXPECT_NE(track_problem(t, at).find("times must increase"), std::string::npos);
  EXPECT_EQ(at, 2u);
  t = three_samples();
  t.samples[1].x = std::nan("");
  EXPECT_NE(track_problem(t, at).find("'x' must be finite"), std::string::npos);
  t = three_samples();
  t.samples[0].t_s = 0.5;
  EXPECT_NE(track_problem(t, at).find("first sample must be at t_s = 0"), std::string::npos);
  t.samples.assign(100001, TrackSample{});
  EXPECT_NE(track_problem(t, at).find("more than the limit"), std::string::npos);
}

// A road of 3 lanes; the replayed HDV H1 changes lanes in front of the MEV.
const char* kReplay = R"(name = "replay"
duration_s = 1.0
dt_s = 0.05
[road]
lanes = 3
lane_width_m = 2.5
[[vehicles]]
id = "M1"
kind = "mev"
lane = 0
x = 0.0
speed = 10.0
[[vehicles]]
id = "H1"
kind = "hdv"
[vehicles.track]
t_s = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5]
x = [20.0, 21.0, 22.1, 23.3, 24.6, 26.0]
y = [3.75, 3.6, 3.3, 2.9, 2.5, 2.2]
heading = [0.0, -0.15, -0.25, -0.3, -0.25, -0.2]
speed = [10.0, 11.0, 12.0, 13.0, 14.0, 14.0]
)";

class TrackFiles : public ::testing::Test {
 protected:
  std::filesystem::path dir() {
    const auto d = std::filesystem::temp_directory_path() /
                   ("dvp_track_" +
                    std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(d);
    return d;
  }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto p = dir() / name;
    std::ofstream(p) << text;
    return p;
  }
  std::string error_of(const std::string& toml) {
    try {
      load_scenario(write("s.toml", toml));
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

TEST_F(TrackFiles, ReplayedHdvMeetsItsTrackAtSampleTimes) {
  const Scenario sc = load_scenario(write("s.toml", kReplay));
  ASSERT_TRUE(sc.vehicles[1].follows_track());
  EXPECT_EQ(sc.vehicles[1].initial.x, 20.0);
  EXPECT_EQ(sc.vehicles[1].initial.y, 3.75);
  const RunRecord r = simulate(sc, {1});
  const auto& track = sc.vehicles[1].track->samples;
  for (std::size_t i = 0; i < track.size(); ++i) {
    const auto& s = r.steps[2 * i].vehicles[1].state;  // steps of 0.05 s, samples 0.1 s apart
    EXPECT_DOUBLE_EQ(s.x, track[i].x) << i;
    EXPECT_DOUBLE_EQ(s.y, track[i].y) << i;
    EXPECT_DOUBLE_EQ(s.heading, track[i].heading) << i;
    EXPECT_DOUBLE_EQ(s.speed, track[i].speed) << i;
  }
  // Past its last sample (0.5 s) it keeps 14 m/s at heading -0.2.
  const auto& end = r.steps.back().vehicles[1].state;
  EXPECT_NEAR(end.x, 26.0 + 14.0 * std::cos(-0.2) * (r.steps.back().t_s - 0.5), 1e-9);
  EXPECT_EQ(end.speed, 14.0);
}

TEST_F(TrackFiles, MevsPerceiveTheReplayedHdvFromItsStateOneStepOld) {
  const RunRecord r = simulate(load_scenario(write("s.toml", kReplay)), {1});
  for (std::size_t k = 1; k < r.steps.size(); ++k) {
    const auto& forecast = r.steps[k].vehicles[1].forecast;
    ASSERT_TRUE(forecast.has_value());
    Track expected;
    predict_hdv(r.steps[k - 1].vehicles[1].state, r.scenario.dt_s, r.scenario.prediction, expected);
    ASSERT_EQ(forecast->size(), expected.points.size());
    for (std::size_t i = 0; i < forecast->size(); ++i) {
      EXPECT_DOUBLE_EQ((*forecast)[i].x, expected.points[i].x) << k << " " << i;
      EXPECT_DOUBLE_EQ((*forecast)[i].y, expected.points[i].y) << k << " " << i;
    }
  }
}

TEST_F(TrackFiles, CsvBesideTheScenario) {
  write("h1.csv", "# recorded\nt_s,x,y,heading,speed\n0,20,3.75,0,10\n0.1,21,3.75,0,10\n");
  const auto toml = replace(kReplay, kReplay + std::string(kReplay).find("[vehicles.track]"),
                            "track = \"h1.csv\"\n");
  const Scenario sc = load_scenario(write("s.toml", toml));
  ASSERT_TRUE(sc.vehicles[1].track.has_value());
  EXPECT_EQ(sc.vehicles[1].track->samples.size(), 2u);
  EXPECT_EQ(sc.vehicles[1].track->samples[1].x, 21.0);
}

TEST_F(TrackFiles, BadCsvTracksNameTheCsv) {
  const std::string toml = replace(kReplay, kReplay + std::string(kReplay).find("[vehicles.track]"),
                                   "track = \"h1.csv\"\n");
  write("h1.csv", "t_s,x,y,heading,speed\n0,20,3.75,0,10\n0.1,21,3.75,0,10\n0.1,22,3.75,0,10\n");
  auto e = error_of(toml);
  EXPECT_NE(e.find("h1.csv:4"), std::string::npos) << e;
  EXPECT_NE(e.find("times must increase"), std::string::npos) << e;
  write("h1.csv", "t_s,x,y,heading,speed\n0,20,3.75,0,nan\n");
  e = error_of(toml);
  EXPECT_NE(e.find("h1.csv:2"), std::string::npos) << e;
  EXPECT_NE(e.find("not a finite number"), std::string::npos) << e;
  std::string many = "t_s,x,y,heading,speed\n";
  for (int i = 0; i <= 100000; ++i) many += std::to_string(i * 0.001) + ",20,3.75,0,0\n";
  write("h1.csv", many);
  e = error_of(toml);
  EXPECT_NE(e.find("h1.csv:100002"), std::string::npos) << e;
  EXPECT_NE(e.find("more than the limit of 100000 samples"), std::string::npos) << e;
  std::filesystem::remove(dir() / "h1.csv");
  e = error_of(toml);
  EXPECT_NE(e.find("h1.csv"), std::string::npos) << e;
}

TEST_F(TrackFiles, BadInlineTracksNameTheScenario) {
  auto e = error_of(replace(kReplay, "t_s = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5]",
                            "t_s = [0.0, 0.1, 0.2, 0.2, 0.4, 0.5]"));
  EXPECT_NE(e.find("s.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("vehicle 'H1': track sample 3: times must increase"), std::string::npos) << e;
  e = error_of(replace(kReplay, "speed = [10.0, 11.0,", "speed = [nan, 11.0,"));
  EXPECT_NE(e.find("must be finite"), std::string::npos) << e;
  e = error_of(replace(kReplay, "speed = [10.0, 11.0, 12.0, 13.0, 14.0, 14.0]", "speed = [10.0]"));
  EXPECT_NE(e.find("track 'speed' has 1 samples, 't_s' has 6"), std::string::npos) << e;
  e = error_of(replace(kReplay, "[vehicles.track]", "x = 3.0\n[vehicles.track]"));
  EXPECT_NE(e.find("'x' comes from its track"), std::string::npos) << e;
  EXPECT_EQ(error_of(replace(kReplay, "[vehicles.track]",
                             "length_m = 4.5\nwidth_m = 2.0\n[vehicles.track]")),
            "");
}

TEST_F(TrackFiles, AnMevStartsFromItsTrackAndPlans) {
  const Scenario sc = load_scenario(write(
      "s.toml", replace(kReplay, "id = \"H1\"\nkind = \"hdv\"", "id = \"H1\"\nkind = \"mev\"")));
  EXPECT_FALSE(sc.vehicles[1].follows_track());
  EXPECT_EQ(sc.vehicles[1].initial.x, 20.0);
  const RunRecord r = simulate(sc, {1});
  EXPECT_TRUE(r.steps[1].vehicles[1].planned.has_value());
}

TEST_F(TrackFiles, ARecordedCarMayStraddleTheEdgeLineAtTheStart) {
  const auto toml = replace(kReplay, "y = [3.75, 3.6,", "y = [0.2, 3.6,");
  EXPECT_EQ(error_of(toml), "");
  EXPECT_NE(error_of(replace(toml, "y = [0.2, 3.6,", "y = [-0.1, 3.6,")).find("off the road"),
            std::string::npos);
}

TEST_F(TrackFiles, OmittedVehiclesAreLeftOut) {
  const Scenario sc = load_scenario(
      write("s.toml", replace(kReplay, "id = \"M1\"\n", "id = \"M1\"\nomit = true\n")));
  ASSERT_EQ(sc.vehicles.size(), 1u);
  EXPECT_EQ(sc.vehicles[0].spec.id, "H1");
}

TEST_F(TrackFiles, RunRecordsKeepTracksAndOnlyWhenThereAreSome) {
  const Scenario sc = load_scenario(write("s.toml", kReplay));
  RunRecord r = simulate(sc, {1});
  const std::string text = to_json_text(r);
  EXPECT_NE(text.find("\"track\""), std::string::npos);
  EXPECT_EQ(parse_run(text, "run.json"), r);
  Scenario plain = sc;
  plain.vehicles[1].track.reset();
  RunRecord p = simulate(plain, {1});
  EXPECT_EQ(to_json_text(p).find("\"track\""), std::string::npos);
}

}  // namespace
}  // namespace dvp::sim
