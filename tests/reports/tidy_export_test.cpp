// `dvp export` tables from a hand-made run record: columns, empty fields where the
// record holds nothing, quoting, numbers that read back exactly, prediction point times.
#include "dvp/reports/tidy_export.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace dvp;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

record::RunRecord small_run() {
  record::RunRecord run;
  run.scenario.name =
      std::string("t");  // not from a literal: GCC 12 warns falsely (-Wrestrict, PR 105651)
  run.scenario.prediction.points = 2;
  run.scenario.prediction.dt_s = 0.07;
  record::VehicleRecord mev;
  mev.spec.id = "M,1";  // a comma: quoted
  mev.spec.kind = record::VehicleKind::kMev;
  mev.spec.mode = record::Mode::kNonCooperative;
  mev.state = {0.1 + 0.2, 1.25, -0.015, 15.0, -2.5, 0.0};
  mev.importance = 0.75;
  mev.planned = record::TrajectoryRecord{{{1.0, 1.25}, {2.0, 1.5}}, 3.5};
  mev.desired = record::TrajectoryRecord{{{1.5, 1.25}, {3.0, 2.0}}, 1e-7};
  record::VehicleRecord hdv;
  hdv.spec.id = "H1";
  hdv.spec.kind = record::VehicleKind::kHdv;
  hdv.state = {22.0, 1.25, 0.0, 0.0, 0.0, 0.0};
  hdv.collided = true;
  hdv.forecast =
      std::vector<record::Point>{{22.0, 1.25}, {22.0, 1.25}};  // not a broadcast: not exported
  record::StepRecord s0{0, 0.0, {mev, hdv}};
  record::StepRecord s1{1, 0.04, {mev, hdv}};
  run.steps = {s0, s1};
  return run;
}

TEST(TidyExport, OneRowPerVehiclePerStep) {
  const auto lines = lines_of(reports::vehicle_steps_csv(small_run()));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], reports::kVehicleStepsCsvHeader);
  EXPECT_EQ(lines[1],
            "0,0,\"M,1\",mev,non_cooperative,0.30000000000000004,1.25,-0.015,15,-2.5,0.75,3.5,1e-"
            "07,false");
  EXPECT_EQ(lines[2], "0,0,H1,hdv,,22,1.25,0,0,0,,,,true");
  EXPECT_EQ(lines[3].substr(0, 7), "1,0.04,");
  // Shortest round-trip form: the text reads back to the very same double.
  EXPECT_EQ(std::strtod("0.30000000000000004", nullptr), 0.1 + 0.2);
}

TEST(TidyExport, PredictedPointsLongTable) {
  const auto lines = lines_of(reports::predicted_points_csv(small_run()));
  // 2 steps x (planned + desired) x 2 points of the MEV; the HDV broadcasts nothing.
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[0], reports::kPredictedPointsCsvHeader);
  EXPECT_EQ(lines[1], "0,\"M,1\",planned,0,0.07,1,1.25");
  EXPECT_EQ(lines[2], "0,\"M,1\",planned,1,0.14,2,1.5");
  EXPECT_EQ(lines[3], "0,\"M,1\",desired,0,0.07,1.5,1.25");
  EXPECT_EQ(lines[4], "0,\"M,1\",desired,1,0.14,3,2");
  // Step 1 starts at t = 0.04: point k is at 0.04 + (k + 1) * 0.07.
  EXPECT_EQ(lines[5], fmt::format("1,\"M,1\",planned,0,{},1,1.25", 0.04 + 0.07));
}

TEST(TidyExport, EmptyRunHasTheHeaderOnly) {
  record::RunRecord run;
  EXPECT_EQ(reports::vehicle_steps_csv(run), std::string(reports::kVehicleStepsCsvHeader) + "\n");
  EXPECT_EQ(reports::predicted_points_csv(run),
            std::string(reports::kPredictedPointsCsvHeader) + "\n");
}

}  // namespace
