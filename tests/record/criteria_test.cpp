// Each criterion kind (criteria_kinds.hpp) on hand-made records whose measures are known,
// and the stranded-MEV definition of criteria.hpp case by case.
#include "dvp/record/criteria.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace dvp::record {
namespace {

constexpr double kDt = 0.04;

// A vehicle of a hand-made record: its state and broadcast plan at each step.
struct Actor {
  VehicleSpec spec;
  std::function<VehicleState(int)> state;
  std::function<std::optional<TrajectoryRecord>(int)> planned = [](int) { return std::nullopt; };
};

Actor mev(const char* id, std::function<VehicleState(int)> state) {
  return {{id, VehicleKind::kMev, 4.0, 1.8}, std::move(state)};
}
Actor hdv(const char* id, double x, double y) {
  return {{id, VehicleKind::kHdv, 4.0, 1.8},
          [x, y](int) { return VehicleState{x, y, 0, 0, 0, 0}; }};
}
// Moving along x at `speed` from x0 in lane `lane` (3 lanes of 2.5 m).
std::function<VehicleState(int)> cruising(double x0, int lane, double speed) {
  return
      [=](int k) { return VehicleState{x0 + speed * k * kDt, 1.25 + 2.5 * lane, 0, speed, 0, 0}; };
}

RunRecord record_of(const std::vector<Actor>& actors, int steps) {
  RunRecord r;
  r.scenario.name = "hand-made";
  r.scenario.dt_s = kDt;
  r.scenario.duration_s = steps * kDt;
  for (const auto& a : actors) r.scenario.vehicles.push_back({a.spec, a.state(0)});
  for (int k = 0; k < steps; ++k) {
    StepRecord st{k, k * kDt, {}};
    for (const auto& a : actors) {
      VehicleRecord v;
      v.spec = a.spec;
      v.state = a.state(k);
      v.planned = a.planned(k);
      st.vehicles.push_back(v);
    }
    r.steps.push_back(st);
  }
  return r;
}

CriterionValue word(const char* s) { return std::string(s); }
CriterionValue list(std::vector<std::string> ids) { return ids; }

Criterion make(const char* kind, std::map<std::string, CriterionValue, std::less<>> fields) {
  return {kind, "a test", std::move(fields), {}};
}

CriterionResult measure(const RunRecord& run, const Criterion& c) {
  const auto r = evaluate_criterion(c, run);
  EXPECT_EQ(r.paper, "a test");
  return r;
}

// A plan whose last two points are (x, y) - (1.05, 0) and (x, y): 15 m/s at 0.07 s.
TrajectoryRecord plan_ending_at(double x, double y) { return {{{x - 1.05, y}, {x, y}}, 0.0}; }

TEST(Criteria, TrajectoryMeasuresDyAbsDyAndEndSpeedAtOneStep) {
  Actor m = mev("M1", cruising(0, 0, 15));
  m.planned = [](int k) { return plan_ending_at(20, k == 1 ? 0.25 : 3.25); };
  const auto run = record_of({m}, 3);
  const auto c = [](const char* measure, int step,
                    std::map<std::string, CriterionValue, std::less<>> bound) {
    bound.insert({{"vehicle", word("M1")},
                  {"step", double(step)},
                  {"of", word("planned")},
                  {"measure", word(measure)}});
    return make("trajectory", bound);
  };
  auto r = measure(run, c("dy", 0, {{"min", 1.0}}));
  EXPECT_TRUE(r.pass);
  EXPECT_DOUBLE_EQ(r.measured, 2.0);
  EXPECT_EQ(r.description, "step 0: M1 planned dy (m) >= 1");
  r = measure(run, c("abs_dy", 1, {{"max", 0.5}}));
  EXPECT_FALSE(r.pass);
  EXPECT_DOUBLE_EQ(r.measured, 1.0);
  r = measure(run, c("end_speed", 2, {{"max", 13.0}}));
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.measured, 15.0, 1e-9);
  r = measure(run, c("dy", 3, {{"min", 1.0}}));
  EXPECT_FALSE(r.pass);
  EXPECT_TRUE(std::isnan(r.measured));
  EXPECT_EQ(r.detail, "the run has steps 0..2 only");
  auto desired = c("dy", 0, {{"min", 1.0}});
  desired.fields["of"] = word("desired");
  r = measure(run, desired);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.detail, "M1 broadcast no desired trajectory at this step");
}

// M1 in lane 0 plans into the gap (lane 1) at odd steps and straight at even ones.
Actor flipping(const char* id, int lane, int flips) {
  Actor m = mev(id, cruising(0, lane, 15));
  const double y = 1.25 + 2.5 * lane;
  m.planned = [y, flips](int k) {
    return plan_ending_at(20, (k % 2 == 1 && k <= flips) ? 3.75 : y);
  };
  return m;
}

TEST(Criteria, PlanFlipsCountsChangesOfTheGapChoice) {
  const auto run = record_of({flipping("M1", 0, 4), flipping("M2", 2, 10)}, 12);
  auto r = measure(run, make("plan_flips", {{"vehicle", word("M1")}, {"lane", 1.0}, {"max", 2.0}}));
  EXPECT_DOUBLE_EQ(r.measured, 4);  // gap at 1 and 3: four changes
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.description, "M1 gap choice (lane 1) flips <= 2");
  r = measure(run, make("plan_flips", {{"vehicle", word("M2")}, {"lane", 1.0}, {"max", 10.0}}));
  EXPECT_DOUBLE_EQ(r.measured, 10);
  EXPECT_TRUE(r.pass);
}

TEST(Criteria, FlipRunIsTheLongestRunOfStepsOverWhichEveryVehicleFlips) {
  const auto run = record_of({flipping("M1", 0, 5), flipping("M2", 2, 10)}, 12);
  // Both flip at steps 1..6 (M1's last gap plan is step 5; it flips back at 6).
  auto r = measure(
      run, make("flip_run", {{"vehicles", list({"M1", "M2"})}, {"lane", 1.0}, {"min", 6.0}}));
  EXPECT_DOUBLE_EQ(r.measured, 7);  // steps 0..6: the first counted, then six flips
  EXPECT_TRUE(r.pass);
  r = measure(run, make("flip_run", {{"vehicles", list({"M2"})}, {"lane", 1.0}, {"min", 12.0}}));
  EXPECT_DOUBLE_EQ(r.measured, 11);
  EXPECT_FALSE(r.pass);
}

// Brakes at 5 m/s^2 from 10 m/s to a stop at step 50 while moving 1 m to the left.
VehicleState braking(int k) {
  const double v = std::max(0.0, 10.0 - 5.0 * k * kDt);
  return {0.0, 1.25 + std::min(1.0, k * 0.02), 0, v, v > 0 ? -5.0 : 0.0, 0};
}

TEST(Criteria, MotionMeasuresOverTheRun) {
  const auto run = record_of({mev("M1", braking)}, 80);
  const auto c = [](const char* m, std::map<std::string, CriterionValue, std::less<>> bound) {
    bound.insert({{"vehicle", word("M1")}, {"measure", word(m)}});
    return make("motion", bound);
  };
  auto r = measure(run, c("min_accel", {{"max", -6.0}}));
  EXPECT_DOUBLE_EQ(r.measured, -5.0);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.description, "M1 minimum acceleration (m/s^2) <= -6");
  r = measure(run, c("final_speed", {{"max", 0.4999}}));
  EXPECT_DOUBLE_EQ(r.measured, 0.0);
  EXPECT_TRUE(r.pass);
  r = measure(run, c("min_speed", {{"min", 0.0}, {"max", 1.0}}));
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.description, "M1 minimum speed (m/s) in 0..1");
  r = measure(run, c("max_lateral_offset", {{"max", 1.0}}));
  EXPECT_NEAR(r.measured, 1.0, 1e-12);
  EXPECT_TRUE(r.pass);
}

TEST(Criteria, BrakesBelowAtSomeStepOrNever) {
  const auto run = record_of({mev("M1", braking), mev("M2", cruising(0, 2, 15))}, 80);
  auto r = measure(run, make("brakes_below", {{"vehicle", word("M1")}, {"speed_mps", 5.0}}));
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.detail, "first below at step 26");  // 10 - 0.2 k < 5 from k = 26
  r = measure(run,
              make("brakes_below", {{"vehicle", word("M2")}, {"speed_mps", 5.0}, {"ever", false}}));
  EXPECT_TRUE(r.pass);
  EXPECT_DOUBLE_EQ(r.measured, 15.0);
  r = measure(run,
              make("brakes_below", {{"vehicle", word("M1")}, {"speed_mps", 5.0}, {"ever", false}}));
  EXPECT_FALSE(r.pass);
}

// Moves from lane `from` to lane `to` between steps 10 and 20.
std::function<VehicleState(int)> changing(double x0, int from, int to) {
  return [=](int k) {
    const double u = std::clamp((k - 10) / 10.0, 0.0, 1.0);
    return VehicleState{x0 + 0.5 * k, 1.25 + 2.5 * (from + u * (to - from)), 0, 12.5, 0, 0};
  };
}

TEST(Criteria, LaneChangeWhoChangesAndWhoDoesNot) {
  const auto run = record_of({mev("M1", changing(0, 0, 1)), mev("M2", cruising(0, 2, 12.5))}, 30);
  auto r = measure(run, make("lane_change", {{"vehicles", list({"M1"})}}));
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.detail, "M1 lane 0 -> 1");
  r = measure(run, make("lane_change", {{"vehicles", list({"M2"})}, {"changes", false}}));
  EXPECT_TRUE(r.pass);
  r = measure(run, make("lane_change", {{"vehicles", list({"M1", "M2"})}}));
  EXPECT_FALSE(r.pass);
  EXPECT_DOUBLE_EQ(r.measured, 1);
}

TEST(Criteria, EntersLaneFirstAndBeforeOthers) {
  const auto run = record_of({mev("M1", changing(0, 0, 1)), mev("M2", changing(0, 2, 1)),
                              mev("M3", cruising(10, 0, 12.5))},
                             30);
  // M1 reaches lane 1 (y >= 2.5) at step 15, M2 (y < 5.0) at step 16.
  auto r = measure(
      run, make("enters_lane", {{"vehicle", word("M1")}, {"lane", 1.0}, {"before", list({"M3"})}}));
  EXPECT_TRUE(r.pass);
  EXPECT_DOUBLE_EQ(r.measured, 15);
  EXPECT_EQ(r.detail, "M3 at no step");
  EXPECT_EQ(r.description, "M1 enters lane 1 before M3 (step)");
  EXPECT_TRUE(measure(run, make("enters_lane",
                                {{"vehicle", word("M1")}, {"lane", 1.0}, {"before", list({"M2"})}}))
                  .pass);
  r = measure(
      run, make("enters_lane", {{"vehicle", word("M2")}, {"lane", 1.0}, {"before", list({"M1"})}}));
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.detail, "M1 at step 15");
  r = measure(run, make("enters_lane", {{"vehicle", word("M3")}, {"lane", 1.0}}));
  EXPECT_FALSE(r.pass);
  EXPECT_DOUBLE_EQ(r.measured, 30);
}

TEST(Criteria, CountsMevsMeetingEveryCondition) {
  const auto run = record_of({mev("M1", changing(0, 0, 1)), mev("M2", cruising(0, 2, 12.5)),
                              mev("M3", braking), hdv("H1", 50, 1.25)},
                             60);
  auto r = measure(run, make("count", {{"speed_kept_at_least", 0.9}, {"min", 2.0}}));
  EXPECT_DOUBLE_EQ(r.measured, 2);
  EXPECT_EQ(r.detail, "M1, M2");
  EXPECT_TRUE(r.pass);
  r = measure(run,
              make("count", {{"speed_kept_at_least", 0.9}, {"changes_lane", true}, {"min", 1.0}}));
  EXPECT_EQ(r.detail, "M1");
  EXPECT_EQ(r.description,
            "MEVs final speed >= 0.9 x initial, in another lane at the end (count) >= 1");
  r = measure(run,
              make("count", {{"accel_at_most", -5.0}, {"steers_at_least_m", 0.5}, {"min", 2.0}}));
  EXPECT_EQ(r.detail, "M3");
  EXPECT_FALSE(r.pass);
  r = measure(run, make("count", {{"beyond_x_m", 20.0}, {"max", 1.0}}));
  EXPECT_EQ(r.detail, "M1, M2");  // both at 29.5 m; M3 brakes where it stands, at x = 0
  EXPECT_FALSE(r.pass);
}

TEST(Criteria, NoCollisionOfAnyOrOfTheListed) {
  auto run = record_of(
      {mev("M1", cruising(0, 0, 10)), mev("M2", cruising(0, 2, 10)), hdv("H1", 30, 1.25)}, 10);
  auto r = measure(run, make("no_collision", {}));
  EXPECT_TRUE(r.pass);
  run.collisions.push_back({7, "M1", "H1", 3.0});
  r = measure(run, make("no_collision", {}));
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.detail, "first: M1 and H1 at step 7");
  EXPECT_TRUE(measure(run, make("no_collision", {{"vehicles", list({"M2"})}})).pass);
}

TEST(Criteria, PassesWhenTheRearIsBeyondTheFrontmostObstacleAndInOrder) {
  // Obstacles' fronts at 27 m; M2 (from 20 m) is beyond (rear >= 27, x >= 29) from step 18,
  // M1 (from 0 m) from step 58; M3 never.
  const auto run =
      record_of({mev("M1", cruising(0, 0, 12.5)), mev("M2", cruising(20, 2, 12.5)),
                 mev("M3", cruising(-40, 1, 12.5)), hdv("H1", 25, 1.25), hdv("H2", 25, 6.25)},
                60);
  auto r = measure(run, make("passes", {{"vehicles", list({"M2", "M1"})},
                                        {"obstacles", list({"H1", "H2"})},
                                        {"in_order", true}}));
  EXPECT_TRUE(r.pass) << r.detail;
  EXPECT_EQ(r.description, "M2, M1 in that order pass H1, H2 (count of 2)");
  EXPECT_EQ(r.detail, "M2 beyond from step 18, M1 beyond from step 58");
  r = measure(run, make("passes", {{"vehicles", list({"M1", "M2"})},
                                   {"obstacles", list({"H1", "H2"})},
                                   {"in_order", true}}));
  EXPECT_FALSE(r.pass);
  r = measure(run, make("passes", {{"vehicles", list({"M1", "M3"})}, {"obstacles", list({"H1"})}}));
  EXPECT_FALSE(r.pass);
  EXPECT_DOUBLE_EQ(r.measured, 1);
  r = measure(run, make("passes", {{"vehicles", list({"M1", "M3"})},
                                   {"obstacles", list({"H1"})},
                                   {"min", 1.0},
                                   {"max", 1.0}}));
  EXPECT_TRUE(r.pass);
  r = measure(
      run,
      make("passes", {{"vehicles", list({"M1"})}, {"obstacles", list({"H1"})}, {"margin_m", 5.0}}));
  EXPECT_FALSE(r.pass);  // M1 ends at 29.5 m, rear 27.5: 0.5 m beyond
}

TEST(Criteria, ACriterionThatDoesNotFitTheRunFailsSayingWhy) {
  const auto run = record_of({mev("M1", cruising(0, 0, 10))}, 5);
  const auto r =
      measure(run, make("passes", {{"vehicles", list({"M9"})}, {"obstacles", list({"M1"})}}));
  EXPECT_FALSE(r.pass);
  EXPECT_NE(r.detail.find("no vehicle 'M9'"), std::string::npos);
  const auto all = evaluate_criteria(run);
  EXPECT_TRUE(all.empty());
}

// --- stranded MEVs (criteria.hpp): 150 steps of 0.04 s = 6 s.
std::function<VehicleState(int)> stopped(double x, int lane) {
  return [=](int) { return VehicleState{x, 1.25 + 2.5 * lane, 0, 0, 0, 0}; };
}

TEST(Stranded, StoppedWithItsOwnLaneClearAhead) {
  const auto run =
      record_of({mev("M1", stopped(0, 0)), hdv("H1", 24.5, 1.25)}, 150);  // 20.5 m to its rear
  EXPECT_EQ(stranded_mevs(run), std::vector<std::string>{"M1"});
  const auto r = measure(run, make("stranded", {}));
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.description, "stranded MEVs (count) <= 0");
  EXPECT_EQ(r.detail, "M1");
  EXPECT_TRUE(measure(run, make("stranded", {{"max", 1.0}})).pass);
}

TEST(Stranded, StoppedBehindAnObstacleWithAFreeLaneBesideAndRoomToTurnOut) {
  // 2 m between bumpers, lane 1 free: it could pull out.
  const auto run = record_of({mev("M1", stopped(0, 0)), hdv("H1", 6, 1.25)}, 150);
  EXPECT_EQ(stranded_mevs(run), std::vector<std::string>{"M1"});
}

TEST(Stranded, WaitingIsNotStranded) {
  // Too close to turn out (1 m), or the lane beside taken within the window, or not for 5 s.
  EXPECT_TRUE(
      stranded_mevs(record_of({mev("M1", stopped(0, 0)), hdv("H1", 5, 1.25)}, 150)).empty());
  EXPECT_TRUE(
      stranded_mevs(
          record_of({mev("M1", stopped(0, 0)), hdv("H1", 6, 1.25), hdv("H2", -9, 3.75)}, 150))
          .empty());
  EXPECT_EQ(stranded_mevs(record_of(
                {mev("M1", stopped(0, 0)), hdv("H1", 6, 1.25), hdv("H2", -11, 3.75)}, 150)),
            std::vector<std::string>{"M1"});  // 11 m behind is outside the window
  EXPECT_TRUE(stranded_mevs(record_of({mev("M1", stopped(0, 0)), hdv("H1", 30, 1.25)}, 124))
                  .empty());  // 4.96 s
  EXPECT_EQ(stranded_mevs(record_of({mev("M1", stopped(0, 0)), hdv("H1", 30, 1.25)}, 125)).size(),
            1u);                                                                         // 5 s
  EXPECT_TRUE(stranded_mevs(record_of({mev("M1", cruising(0, 0, 0.2))}, 150)).empty());  // moving
}

}  // namespace
}  // namespace dvp::record
