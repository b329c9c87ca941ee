// `dvp export --format commonroad` from a hand-made run record: one lanelet per lane,
// every vehicle a dynamic obstacle with a state per step, numbers as xs:decimal (no
// exponent), the planning problem at the first MEV. tests/cli/interop_test.cpp checks
// the output against CommonRoad's schema with xmllint.
#include "dvp/reports/commonroad_export.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dvp/base/error.hpp"

using namespace dvp;

namespace {

record::RunRecord two_vehicles(int steps) {
  record::RunRecord run;
  run.scenario.name = std::string("t<&>");  // escaped in attributes
  run.scenario.dt_s = 0.04;
  run.scenario.road = {2, 3.5};
  record::VehicleSetup h{{"H1", record::VehicleKind::kHdv, 4.0, 1.8},
                         {30.0, 1.75, 0.0, 0.0, 0.0, 0.0}};
  record::VehicleSetup m{{"M1", record::VehicleKind::kMev, 4.0, 1.8},
                         {0.0, 5.25, 0.0, 10.0, 0.0, 0.0}};
  run.scenario.vehicles = {h, m};
  for (int k = 0; k < steps; ++k) {
    record::StepRecord st{k, k * 0.04, {}};
    st.vehicles.push_back({h.spec, h.initial, false, {}, {}, 0.0, std::nullopt, {}});
    auto ms = m.initial;
    ms.x = 0.4 * k + 1e-9;  // a tiny fraction: fixed notation, never 1e-09
    st.vehicles.push_back({m.spec, ms, false, {}, {}, 0.0, std::nullopt, {}});
    run.steps.push_back(st);
  }
  return run;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(CommonRoadExport, LaneletsObstaclesAndThePlanningProblem) {
  const std::string x = reports::commonroad_xml(two_vehicles(3), "2026-01-02");
  EXPECT_NE(
      x.find("commonRoadVersion=\"2020a\" benchmarkID=\"t&lt;&amp;&gt;\" date=\"2026-01-02\""),
      std::string::npos);
  EXPECT_NE(x.find("timeStepSize=\"0.04\""), std::string::npos);
  EXPECT_EQ(count(x, "<lanelet id="), 2u);
  EXPECT_NE(x.find("<lanelet id=\"1\"><leftBound><point><x>-20.000000</x><y>3.500000</y>"),
            std::string::npos);
  EXPECT_NE(x.find("<dynamicObstacle id=\"100\">"), std::string::npos);
  EXPECT_NE(x.find("<dynamicObstacle id=\"101\">"), std::string::npos);
  EXPECT_EQ(count(x, "<state>"), 4u);  // steps 1 and 2 of both
  EXPECT_EQ(x.find("e-"), std::string::npos);
  // The MEV (second) is the planning problem, at x = 0.
  EXPECT_NE(x.find("<planningProblem "
                   "id=\"102\"><initialState><position><point><x>0.000000</x><y>5.250000</y>"),
            std::string::npos);
  EXPECT_NE(x.find("<intervalEnd>2</intervalEnd>"), std::string::npos);
}

TEST(CommonRoadExport, ASingleStepHasNoTrajectory) {
  EXPECT_THROW(reports::commonroad_xml(two_vehicles(1), "2026-01-02"), InputError);
}

}  // namespace
