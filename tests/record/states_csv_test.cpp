// `dvp import csv`: initial states from a CSV become a scenario file the loader accepts;
// every problem in the CSV is one InputError naming FILE:LINE.
#include "dvp/record/states_csv.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dvp/base/csv.hpp"
#include "dvp/base/error.hpp"

using namespace dvp;

namespace {

const record::StatesCsvOptions kOptions{"imported", 3, 2.5, 4.0};

std::string error_of(const std::string& csv, const record::StatesCsvOptions& options = kOptions) {
  try {
    record::convert_states_csv(csv, "states.csv", options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StatesCsv, ConvertsASample) {
  const std::string csv =
      "# exported from a traffic log\n"
      "id,kind,lane,y,x,speed,heading,mode\n"
      "M1,mev,0,,0,15,,\n"
      "\n"
      "M2,mev,,3.9,-5.5,12.25,0.01,non_cooperative\r\n"
      "\"H 1\",hdv,0,,22,0,,\n";
  const auto c = record::convert_states_csv(csv, "states.csv", kOptions);
  const record::Scenario& s = c.scenario;
  EXPECT_EQ(s.name, "imported");
  EXPECT_EQ(s.duration_s, 4.0);
  EXPECT_EQ(s.road.lanes, 3);
  ASSERT_EQ(s.vehicles.size(), 3u);
  EXPECT_EQ(s.vehicles[0].spec.id, "M1");
  EXPECT_EQ(s.vehicles[0].initial.y, s.road.lane_centre_m(0));
  EXPECT_EQ(s.vehicles[0].initial.speed, 15.0);
  EXPECT_EQ(s.vehicles[1].initial.y, 3.9);
  EXPECT_EQ(s.vehicles[1].initial.x, -5.5);
  EXPECT_EQ(s.vehicles[1].initial.heading, 0.01);
  EXPECT_EQ(s.vehicles[1].spec.mode, record::Mode::kNonCooperative);
  EXPECT_EQ(s.vehicles[2].spec.id, "H 1");
  EXPECT_EQ(s.vehicles[2].spec.kind, record::VehicleKind::kHdv);
  EXPECT_EQ(s.vehicles[2].spec.length_m, 4.0);
  // The text written is what was parsed.
  EXPECT_EQ(record::parse_scenario_text(c.toml_text, "again.toml"), s);
}

TEST(StatesCsv, EveryProblemNamesFileAndLine) {
  const std::string header = "id,kind,lane,x,speed\n";
  EXPECT_EQ(error_of("id,kind,lane,x\nM1,mev,0,0\n"), "states.csv:1: missing column 'speed'");
  EXPECT_EQ(error_of("id,kind,x,speed\nM1,mev,0,1\n"),
            "states.csv:1: missing column 'lane' or 'y' (one is needed)");
  EXPECT_NE(error_of("id,kind,lane,x,speed,colour\n").find("states.csv:1: unknown column 'colour'"),
            std::string::npos);
  EXPECT_EQ(error_of(header + "M1,mev,0,nan,15\n"),
            "states.csv:2: x: 'nan' is not a finite number");
  EXPECT_EQ(error_of(header + "M1,mev,0,0,fast\n"),
            "states.csv:2: speed: 'fast' is not a finite number");
  EXPECT_EQ(error_of(header + "M1,car,0,0,15\n"), "states.csv:2: kind: 'car' is not mev or hdv");
  EXPECT_EQ(error_of(header + "M1,mev,0,0,15\n\nM1,mev,1,0,15\n"),
            "states.csv:4: duplicate id 'M1' (first on line 2)");
  EXPECT_EQ(error_of(header + "M1,mev,0,0\n"),
            "states.csv:2: expected 5 fields (as the header), got 4");
  EXPECT_EQ(error_of(header + "M1,mev,3,0,15\n"),
            "states.csv:2: lane: '3' is not a lane of the 3-lane road (0..2)");
  EXPECT_EQ(error_of(header + "M1,mev,0,0,-1\n"), "states.csv:2: speed: -1 is outside 0..100 m/s");
  EXPECT_EQ(error_of("id,kind,lane,y,x,speed\nM1,mev,0,1.25,0,15\n"),
            "states.csv:2: vehicle 'M1' needs exactly one of lane or y");
  EXPECT_EQ(error_of(header + "\"M1,mev,0,0,15\n"), "states.csv:2: unclosed quote");
  EXPECT_EQ(error_of("id,kind,lane,x,speed,mode\nH1,hdv,0,0,0,cooperative\n"),
            "states.csv:2: mode: 'cooperative' is for MEVs (an HDV never cooperates)");
  EXPECT_EQ(error_of(""),
            "states.csv: no header line (expected columns id,kind,x,speed and lane or y)");
  EXPECT_EQ(error_of(header), "states.csv: no vehicle rows after the header");
}

TEST(StatesCsv, WholeScenarioChecksComeFromTheLoader) {
  // Two vehicles on top of each other: only the whole scenario shows it.
  const std::string e = error_of("id,kind,lane,x,speed\nM1,mev,0,0,15\nM2,mev,0,1,15\n");
  EXPECT_EQ(e.rfind("states.csv (converted):", 0), 0u) << e;
  EXPECT_NE(e.find("M1"), std::string::npos) << e;
}

TEST(Csv, SplitsQuotedFields) {
  std::string problem;
  const auto f = split_csv_line("a,\"b,c\",\"say \"\"hi\"\"\",", problem);
  ASSERT_TRUE(f);
  EXPECT_EQ(*f, (std::vector<std::string>{"a", "b,c", "say \"hi\"", ""}));
  EXPECT_FALSE(split_csv_line("a,b\"c", problem));
  EXPECT_EQ(problem, "a quote inside an unquoted field");
  EXPECT_FALSE(split_csv_line("\"a\"b", problem));
  EXPECT_EQ(problem, "text after a closing quote");
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,\"b\""), "\"a,\"\"b\"\"\"");
}

}  // namespace
