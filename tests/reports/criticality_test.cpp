// TTC, THW and the time below the TTC threshold from a hand-made run record: an MEV
// closing in on an HDV ahead in its lane, with one alongside it (not ahead) and one in
// another lane (not in its lane).
#include "dvp/reports/criticality.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dvp/reports/metrics.hpp"
#include "dvp/reports/plot.hpp"

using namespace dvp;

namespace {

record::VehicleRecord vehicle(const char* id, record::VehicleKind kind, double x, double y,
                              double speed) {
  record::VehicleRecord v;
  v.spec = {id, kind, 4.0, 1.8};
  v.state = {x, y, 0.0, speed, 0.0, 0.0};
  return v;
}

// dt 1 s; M1 at 10 m/s behind H1 at 5 m/s in lane 0: gaps 20, 15, 10, 5 m.
record::RunRecord closing_in() {
  record::RunRecord run;
  run.scenario.dt_s = 1.0;
  run.scenario.road = {2, 3.5};
  for (int k = 0; k < 4; ++k) {
    record::StepRecord st{k, k * 1.0, {}};
    st.vehicles.push_back(vehicle("M1", record::VehicleKind::kMev, 10.0 * k, 1.75, 10.0));
    st.vehicles.push_back(vehicle("H1", record::VehicleKind::kHdv, 24.0 + 5.0 * k, 1.75, 5.0));
    st.vehicles.push_back(
        vehicle("H2", record::VehicleKind::kHdv, 10.0 * k + 1.0, 0.5, 0.0));  // alongside
    st.vehicles.push_back(
        vehicle("H3", record::VehicleKind::kHdv, 10.0 * k + 6.0, 5.25, 0.0));  // lane 1
    run.steps.push_back(st);
  }
  return run;
}

TEST(Criticality, TtcAndThwToTheVehicleAheadInTheLane) {
  const auto mevs = reports::mev_criticality(closing_in());
  ASSERT_EQ(mevs.size(), 1u);
  EXPECT_EQ(mevs[0].id, "M1");
  const auto& c = mevs[0].measures;
  ASSERT_TRUE(c.min_ttc_s && c.min_thw_s);
  EXPECT_DOUBLE_EQ(*c.min_ttc_s, 1.0);   // 5 m closing at 5 m/s
  EXPECT_DOUBLE_EQ(*c.min_thw_s, 0.5);   // 5 m at 10 m/s
  EXPECT_DOUBLE_EQ(c.ttc_below_s, 1.0);  // one step of 1 s below 1.5 s
}

TEST(Criticality, NothingAheadOrNotClosingGivesNoValue) {
  auto run = closing_in();
  for (auto& st : run.steps) st.vehicles[1].state.speed = 20.0;  // H1 pulls away
  const auto c = reports::mev_criticality(run)[0].measures;
  EXPECT_FALSE(c.min_ttc_s.has_value());
  EXPECT_TRUE(c.min_thw_s.has_value());
  EXPECT_EQ(c.ttc_below_s, 0.0);
  for (auto& st : run.steps) st.vehicles[1].state.y = 5.25;  // and out of the lane
  EXPECT_FALSE(reports::mev_criticality(run)[0].measures.min_thw_s.has_value());
}

TEST(Criticality, ACollidedMevIsNotMeasuredAndTheRunTakesTheSmallest) {
  auto run = closing_in();
  run.steps[3].vehicles[0].collided = true;
  EXPECT_DOUBLE_EQ(*reports::mev_criticality(run)[0].measures.min_ttc_s, 2.0);
  const reports::Criticality run_c = reports::run_criticality(
      {{"A", {1.5, 0.7, 2.0}}, {"B", {0.9, 1.2, 0.5}}, {"C", {std::nullopt, std::nullopt, 0.0}}});
  EXPECT_EQ(run_c.min_ttc_s, 0.9);
  EXPECT_EQ(run_c.min_thw_s, 0.7);
  EXPECT_EQ(run_c.ttc_below_s, 2.5);
  EXPECT_EQ(reports::compute_metrics(closing_in()).criticality.min_ttc_s, 1.0);
}

TEST(Criticality, OverTimeIsWhatTheMinimaAndThePlotsAreTakenFrom) {
  const auto run = closing_in();
  const auto over_time = reports::criticality_over_time(run);
  ASSERT_EQ(over_time.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    ASSERT_EQ(over_time[k].size(), 1u);
    EXPECT_EQ(over_time[k][0].ttc_s, 4.0 - k);              // gaps 20, 15, 10, 5 m at 5 m/s
    EXPECT_EQ(over_time[k][0].thw_s, (20.0 - 5 * k) / 10);  // at 10 m/s
  }
  EXPECT_EQ(reports::mev_ids(run), std::vector<std::string>{"M1"});
  // The use-case page's TTC and THW plots draw these values, the TTC one with its threshold.
  const auto plots = reports::run_plots(run);
  const auto find = [&](const std::string& stem) {
    for (const auto& p : plots) {
      if (p.stem == stem) return p.spec;
    }
    ADD_FAILURE() << "no plot " << stem;
    return reports::PlotSpec{};
  };
  const auto ttc = find("ttc");
  ASSERT_EQ(ttc.series.size(), 2u);
  EXPECT_EQ(ttc.series[0].label, "M1");
  EXPECT_EQ(ttc.series[0].y, (std::vector<double>{4.0, 3.0, 2.0, 1.0}));
  EXPECT_EQ(ttc.series[1].y,
            (std::vector<double>{reports::kTtcThresholdS, reports::kTtcThresholdS}));
  EXPECT_TRUE(ttc.series[1].dashed);
  EXPECT_EQ(ttc.y_min, 0.0);
  EXPECT_EQ(ttc.y_max, 4.0);
  const auto thw = find("thw");
  ASSERT_EQ(thw.series.size(), 1u);
  EXPECT_EQ(thw.series[0].y, (std::vector<double>{2.0, 1.5, 1.0, 0.5}));
  // Undefined steps are gaps in the line.
  auto pulling_away = run;
  for (auto& st : pulling_away.steps) st.vehicles[1].state.speed = 20.0;
  for (const auto& p : reports::run_plots(pulling_away)) {
    if (p.stem == "ttc") {
      EXPECT_TRUE(std::isnan(p.spec.series[0].y[0]));
    }
  }
}

}  // namespace
