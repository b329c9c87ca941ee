// Outcome metrics on hand-made run records.
#include "dvp/reports/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "dvp/base/error.hpp"
#include "dvp/base/splitmix.hpp"

using namespace dvp;

namespace {

record::VehicleRecord vehicle(const std::string& id, record::VehicleKind kind, double x, double y,
                              double speed, double heading = 0.0) {
  record::VehicleRecord v;
  v.spec.id = id;
  v.spec.kind = kind;
  v.spec.length_m = 4.0;
  v.spec.width_m = 2.0;
  v.state.x = x;
  v.state.y = y;
  v.state.speed = speed;
  v.state.heading = heading;
  return v;
}

record::RunRecord two_step_run() {
  record::RunRecord run;
  run.scenario.name = "t";
  run.scenario.road.lanes = 3;
  run.scenario.road.lane_width_m = 2.5;
  record::StepRecord s0;
  s0.vehicles = {vehicle("M1", record::VehicleKind::kMev, 0, 1.25, 10.0),
                 vehicle("M2", record::VehicleKind::kMev, -20, 6.25, 8.0),
                 vehicle("O1", record::VehicleKind::kHdv, 30, 1.25, 0.0),
                 vehicle("O2", record::VehicleKind::kHdv, 34.5, 1.25, 0.0)};
  record::StepRecord s1 = s0;
  s1.step = 1;
  s1.t_s = 0.04;
  s1.vehicles[0].state = {20.0, 3.75, 0.0, 7.5, 0.0, 0.0};  // M1 moved to lane 1
  s1.vehicles[1].state = {0.0, 6.25, 0.0, 8.0, 0.0, 0.0};
  run.steps = {s0, s1};
  run.outcome = {0.0, 2.5, 2.5};
  return run;
}

}  // namespace

TEST(Metrics, RectangleGapAxisAlignedDiagonalAndOverlap) {
  using record::VehicleKind;
  // Bumper to bumper, 1 m apart along x (lengths 4 m: centres 5 m apart).
  EXPECT_NEAR(reports::rectangle_gap_m(vehicle("a", VehicleKind::kMev, 0, 0, 0),
                                       vehicle("b", VehicleKind::kHdv, 5, 0, 0)),
              1.0, 1e-12);
  // Side by side: widths 2 m, centres 3 m apart in y.
  EXPECT_NEAR(reports::rectangle_gap_m(vehicle("a", VehicleKind::kMev, 0, 0, 0),
                                       vehicle("b", VehicleKind::kHdv, 0, 3, 0)),
              1.0, 1e-12);
  // Corner to corner: 3 m in x and 4 m in y beyond the boxes -> 5 m.
  EXPECT_NEAR(reports::rectangle_gap_m(vehicle("a", VehicleKind::kMev, 0, 0, 0),
                                       vehicle("b", VehicleKind::kHdv, 7, 6, 0)),
              5.0, 1e-12);
  // Overlapping -> 0.
  EXPECT_EQ(reports::rectangle_gap_m(vehicle("a", VehicleKind::kMev, 0, 0, 0),
                                     vehicle("b", VehicleKind::kHdv, 3, 1, 0)),
            0.0);
  // A vehicle turned 90 degrees: its half length now lies along y.
  EXPECT_NEAR(
      reports::rectangle_gap_m(vehicle("a", VehicleKind::kMev, 0, 0, 0),
                               vehicle("b", VehicleKind::kHdv, 0, 4, 0, std::numbers::pi / 2)),
      1.0, 1e-9);
  // 45 degrees: the nearest feature is an edge of the turned box against a corner of
  // the other, closer than the turned box's corner (0.499 m): about 0.404 m.
  const double gap =
      reports::rectangle_gap_m(vehicle("a", VehicleKind::kMev, 0, 0, 0),
                               vehicle("b", VehicleKind::kHdv, 4.2, 2.2, 0, std::numbers::pi / 4));
  EXPECT_NEAR(gap, (4.2 + 2.2 - 2.0 * std::sqrt(2.0) - 3.0) / std::sqrt(2.0), 1e-9);
}

TEST(Metrics, ComputeMetricsCountsAndSpeedsAndLanes) {
  const auto m = reports::compute_metrics(two_step_run());
  EXPECT_EQ(m.mevs, 2);
  EXPECT_EQ(m.hdvs, 2);
  EXPECT_EQ(m.steps, 2);
  ASSERT_EQ(m.mev.size(), 2u);
  EXPECT_EQ(m.mev[0].id, "M1");
  ASSERT_TRUE(m.mev[0].speed_kept.has_value());
  EXPECT_DOUBLE_EQ(*m.mev[0].speed_kept, 0.75);
  EXPECT_EQ(m.mev[0].start_lane, 0);
  EXPECT_EQ(m.mev[0].end_lane, 1);
  EXPECT_DOUBLE_EQ(*m.mev[1].speed_kept, 1.0);
  EXPECT_FALSE(m.mev[1].changed_lane());
  EXPECT_EQ(m.lane_changes, 1);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_DOUBLE_EQ(m.halting_cost, 2.5);
  // O1 and O2 are 0.5 m apart but that pair has no MEV; the closest MEV pair is M1 at
  // (20, 3.75) and O1 at (30, 1.25): x gap 6 m, y gap 0.5 m -> sqrt(36.25).
  EXPECT_NEAR(m.min_separation.gap_m, std::sqrt(36.25), 1e-12);
  EXPECT_EQ(m.min_separation.step, 1);
  EXPECT_EQ(m.min_separation.a, "M1");
  EXPECT_EQ(m.min_separation.b, "O1");
  const auto series = reports::min_separation_series(two_step_run());
  ASSERT_EQ(series.size(), 2u);
  EXPECT_NEAR(series[1], std::sqrt(36.25), 1e-12);
  EXPECT_GT(series[0], series[1]);
}

TEST(Metrics, CollisionsMarkTheMevsInvolved) {
  auto run = two_step_run();
  run.collisions.push_back({1, "M2", "O1", 120.0});
  run.outcome.collision_cost = 120.0;
  const auto m = reports::compute_metrics(run);
  EXPECT_EQ(m.collisions, 1);
  EXPECT_DOUBLE_EQ(m.collision_cost, 120.0);
  EXPECT_FALSE(m.mev[0].collided);
  EXPECT_TRUE(m.mev[1].collided);
  const std::string line = reports::outcome_line("t", m);
  EXPECT_NE(line.find("1 collision (cost 120.0)"), std::string::npos) << line;
  EXPECT_NE(line.find("M1 0.75"), std::string::npos) << line;
  EXPECT_NE(line.find("1 lane change,"), std::string::npos) << line;
}

TEST(Metrics, MevStartingAtRestHasNoSpeedKept) {
  auto run = two_step_run();
  run.steps[0].vehicles[1].state.speed = 0.0;
  const auto m = reports::compute_metrics(run);
  EXPECT_FALSE(m.mev[1].speed_kept.has_value());
  EXPECT_NE(reports::outcome_line("t", m).find("M2 -"), std::string::npos);
}

TEST(Metrics, EmptyOrInconsistentRecordsAreInputErrors) {
  record::RunRecord empty;
  EXPECT_THROW(reports::compute_metrics(empty), InputError);
  auto run = two_step_run();
  run.steps[1].vehicles.pop_back();
  EXPECT_THROW(reports::compute_metrics(run), InputError);
  run = two_step_run();
  std::swap(run.steps[1].vehicles[0], run.steps[1].vehicles[1]);
  EXPECT_THROW(reports::compute_metrics(run), InputError);
}

// A plan flips when it switches between ending in another lane and keeping the
// lane; each MEV's count, and the run's broadcasts and the ones the V2V link lost.
TEST(Metrics, PlanFlipsPassingAndLostMessages) {
  auto run = two_step_run();
  run.steps.push_back(run.steps[1]);
  run.steps.back().step = 2;
  auto plan_to = [](double y) { return record::TrajectoryRecord{{{1.0, y}}, 0.0}; };
  // M1: keep (ends in lane 0 while in lane 0), change (lane 2 while in lane 1), keep.
  run.steps[0].vehicles[0].planned = plan_to(1.25);
  run.steps[1].vehicles[0].planned = plan_to(6.25);
  run.steps[2].vehicles[0].planned = plan_to(3.75);
  EXPECT_EQ(reports::lane_change_plans(run, 0), (std::vector<bool>{false, true, false}));
  run.steps[2].vehicles[1].lost_by = {"M1"};
  const auto m = reports::compute_metrics(run);
  EXPECT_EQ(m.mev[0].plan_flips, 2);
  EXPECT_EQ(m.mev[1].plan_flips, 0);  // no plan recorded: never a lane change
  EXPECT_EQ(m.max_plan_flips, 2);
  EXPECT_EQ(m.messages, 6);  // 3 steps x 2 cooperating MEVs x 1 receiver each
  EXPECT_EQ(m.lost_messages, 1);
  // M1 ends at x = 20, behind O1 (30) and O2 (34.5), which started ahead of it.
  EXPECT_FALSE(m.mev[0].passed);
  EXPECT_FALSE(m.mev[1].passed);
  EXPECT_EQ(m.mevs_passed, 0);
  run.steps[2].vehicles[0].state.x = 40.0;
  EXPECT_TRUE(reports::compute_metrics(run).mev[0].passed);
}

// The pruned search finds the pair the scan of every pair does, ties included: random
// traffic, vehicles of several sizes, headings, MEVs and HDVs, and rows of equal gaps.
TEST(Metrics, MinSeparationIsTheScanOfEveryPair) {
  dvp::SplitMix64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    record::StepRecord step;
    step.step = trial;
    const int n = 2 + static_cast<int>(rng.next() % 40);
    const bool grid = trial % 4 == 0;  // equal gaps everywhere
    const auto name = [](int k) {
      std::string id = "V";
      id += std::to_string(k);
      return id;
    };
    for (int k = 0; k < n; ++k) {
      const auto kind = rng.next() % 3 == 0 ? record::VehicleKind::kHdv : record::VehicleKind::kMev;
      auto v = grid ? vehicle(name(k), kind, 6.0 * (k / 3), 3.0 * (k % 3), 10.0)
                    : vehicle(name(k), kind, 200.0 * rng.unit(), 12.0 * rng.unit(), 10.0,
                              0.4 * (rng.unit() - 0.5));
      if (!grid) v.spec.length_m = 3.0 + 10.0 * rng.unit();
      step.vehicles.push_back(v);
    }
    reports::Separation scan;
    scan.gap_m = std::numeric_limits<double>::infinity();
    const auto& v = step.vehicles;
    for (std::size_t i = 0; i < v.size(); ++i) {
      for (std::size_t j = i + 1; j < v.size(); ++j) {
        if (v[i].spec.kind != record::VehicleKind::kMev &&
            v[j].spec.kind != record::VehicleKind::kMev)
          continue;
        const double gap = reports::rectangle_gap_m(v[i], v[j]);
        if (gap < scan.gap_m) scan = {gap, step.step, v[i].spec.id, v[j].spec.id};
      }
    }
    const reports::Separation found = reports::min_separation_at(step);
    ASSERT_EQ(found.gap_m, scan.gap_m) << "trial " << trial;
    ASSERT_EQ(found.a, scan.a) << "trial " << trial;
    ASSERT_EQ(found.b, scan.b) << "trial " << trial;
    ASSERT_EQ(found.step, scan.step) << "trial " << trial;
  }
}
