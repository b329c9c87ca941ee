// The safe default as a check on the executed plan (II.A's "the default behaviour
// is the safe behaviour"): what counts as running into something, and when a plan gives
// way to braking straight.
#include "safe_default.hpp"

#include <gtest/gtest.h>

#include "dvp/record/scenario.hpp"
#include "test_util.hpp"

namespace dvp::sim {
namespace {

using Source = cost::Opponent::Source;

// A track standing still at (x, y) over the default horizon.
Track standing_at(double x, double y) { return test::hdv_at({x, y, 0, 0, 0, 0}); }

// Points of a vehicle driving at 15 m/s along y = 1.25 from x = 0, on the default grid.
std::vector<TrajectoryPoint> straight_at_15() {
  std::vector<TrajectoryPoint> pts;
  predict({0, 1.25, 0, 15, 0, 0}, std::vector<Controls>(3), Prediction{}, 0.0, pts);
  return pts;
}

TEST(SafeDefault, RunsIntoWhatIsAheadWhateverItsWeights) {
  const auto pts = straight_at_15();
  const Track ahead = standing_at(20, 1.25);
  // Weights 0 (Fig. 1-3's zeroed collision weights): the rectangles still meet.
  EXPECT_TRUE(runs_into_any(pts, 2.0, 0.9,
                            std::vector<cost::Opponent>{{&ahead, 0.0, 0.0, Source::kHdv}}, 0.0));
  EXPECT_TRUE(runs_into_any(
      pts, 2.0, 0.9, std::vector<cost::Opponent>{{&ahead, 0.0, 0.0, Source::kPlanned}}, 0.0));
  // Another MEV's desired trajectory is not what it will do.
  EXPECT_FALSE(runs_into_any(
      pts, 2.0, 0.9, std::vector<cost::Opponent>{{&ahead, 1.0, 1.0, Source::kDesired}}, 0.0));
  // In the next lane, 2.5 m across: 0.7 m apart, so only a 0.8 m inflation closes it.
  const Track beside = standing_at(20, 3.75);
  EXPECT_FALSE(runs_into_any(pts, 2.0, 0.9,
                             std::vector<cost::Opponent>{{&beside, 1.0, 1.0, Source::kHdv}}, 0.0));
  EXPECT_TRUE(runs_into_any(pts, 2.0, 0.9,
                            std::vector<cost::Opponent>{{&beside, 1.0, 1.0, Source::kHdv}}, 0.8));
}

TEST(SafeDefault, AnMevFromBehindIsTheOneToBrakeButAnHdvIsNot) {
  // Standing still at x = 0; the other closes from behind at 20 m/s.
  std::vector<TrajectoryPoint> still;
  predict({0, 1.25, 0, 0, 0, 0}, std::vector<Controls>(3), Prediction{}, 0.0, still);
  const Track behind = test::hdv_at({-15, 1.25, 0, 20, 0, 0});
  EXPECT_FALSE(runs_into_any(
      still, 2.0, 0.9, std::vector<cost::Opponent>{{&behind, 1.0, 1.0, Source::kPlanned}}, 0.0));
  EXPECT_TRUE(runs_into_any(still, 2.0, 0.9,
                            std::vector<cost::Opponent>{{&behind, 1.0, 1.0, Source::kHdv}}, 0.0));
}

// An HDV behind, in the lane the plan ends in, that closes in faster than the plan drives:
// unsafe when it would reach the plan's rectangle within the time given, whatever lies
// beyond the horizon; not one that is slower, in another lane, or ahead.
TEST(SafeDefault, AFasterHdvBehindThePlansEndIsAThreat) {
  const auto pts = straight_at_15();
  const TrajectoryPoint& end = pts.back();
  const auto threat = [&](const VehicleState& hdv, double behind_s) {
    const Track t = test::hdv_at(hdv);
    return faster_hdv_behind(end, 2.0, 0.9,
                             std::vector<cost::Opponent>{{&t, 1.0, 1.0, Source::kHdv}}, behind_s);
  };
  // 20 m/s from 40 m behind: at the plan's end the gap between the rectangles closes at
  // 5 m/s, and the HDV reaches the plan's rectangle in gap / 5 s (about 5.6 s).
  const Track far = test::hdv_at({-40, 1.25, 0, 20, 0, 0});
  const double gap = end.state.x - far.points.back().x - 4.0;
  const double reach_s = gap / (20.0 - 15.0);
  EXPECT_NEAR(reach_s, 5.6, 0.2);
  EXPECT_TRUE(threat({-40, 1.25, 0, 20, 0, 0}, reach_s + 0.1));
  EXPECT_FALSE(threat({-40, 1.25, 0, 20, 0, 0}, reach_s - 0.1));
  EXPECT_FALSE(threat({-40, 1.25, 0, 14, 0, 0}, 30.0));  // slower
  EXPECT_FALSE(threat({-40, 3.75, 0, 20, 0, 0}, 30.0));  // the next lane
  EXPECT_FALSE(threat({40, 1.25, 0, 20, 0, 0}, 30.0));   // ahead
  // Another MEV's plan is not an HDV's forecast: it hears this plan and brakes.
  const Track mev = test::hdv_at({-40, 1.25, 0, 20, 0, 0});
  EXPECT_FALSE(faster_hdv_behind(
      end, 2.0, 0.9, std::vector<cost::Opponent>{{&mev, 1.0, 1.0, Source::kPlanned}}, 30.0));
}

cost::CostContext context_at(const VehicleState& s, std::span<const cost::Opponent> opponents) {
  return {s, 0.0, 4.0, 1.8, Prediction{}, Road{3, 2.5}, default_weights(), opponents};
}

TEST(SafeDefault, APlanIntoAnObstacleGivesWayToBrakingThatStaysShortOfIt) {
  // Holding 15 m/s ends the horizon (1.61 s) at x = 24.15, into an obstacle whose rear is
  // at 23; braking straight at 2 m/s^2 ends it at 22.2 (front 24.2, still into it), at 4 at
  // 20.2 (front 22.2, short of it).
  const Track obstacle = standing_at(25, 1.25);
  const std::vector<cost::Opponent> opp{{&obstacle, 1.0, 1.0, Source::kHdv}};
  const auto c = context_at({0, 1.25, 0, 15, 0, 0}, opp);
  PlannerScratch scratch;
  Plan plan{std::vector<Controls>(3), 123.0};
  int evaluations = 0;
  ASSERT_TRUE(apply_safe_default(c, 8.0, 0, 0.0, scratch, plan, evaluations));
  std::vector<TrajectoryPoint> pts;
  predict(c.start, plan.controls, Prediction{}, 0.0, pts);
  EXPECT_FALSE(runs_into_any(pts, 2.0, 0.9, opp, 0.0));
  EXPECT_EQ(evaluations, 3);  // 4, 6 and 8 m/s^2 are safe and costed; 2 is not
  std::vector<std::vector<Controls>> safe(3);
  for (int k = 0; k < 3; ++k) brake_straight(c, 4.0 + 2.0 * k, safe[static_cast<std::size_t>(k)]);
  EXPECT_TRUE(plan.controls == safe[0] || plan.controls == safe[1] || plan.controls == safe[2]);
  EXPECT_EQ(plan.cost, cost::total(c, plan.controls, scratch.cost));
}

TEST(SafeDefault, AClearPlanOrAHopelessOneIsLeftAsItIs) {
  PlannerScratch scratch;
  int evaluations = 0;
  const Track far = standing_at(60, 1.25);  // beyond the 1.61 s horizon at 15 m/s
  const std::vector<cost::Opponent> clear{{&far, 1.0, 1.0, Source::kHdv}};
  Plan plan{std::vector<Controls>(3), 7.0};
  EXPECT_FALSE(apply_safe_default(context_at({0, 1.25, 0, 15, 0, 0}, clear), 8.0, 0, 0.0, scratch,
                                  plan, evaluations));
  EXPECT_EQ(plan.controls, std::vector<Controls>(3));
  EXPECT_EQ(plan.cost, 7.0);
  // 8 m ahead at 15 m/s: no braking up to 8 m/s^2 stops short, so the plan stays.
  const Track near = standing_at(12, 1.25);
  const std::vector<cost::Opponent> hopeless{{&near, 1.0, 1.0, Source::kHdv}};
  EXPECT_FALSE(apply_safe_default(context_at({0, 1.25, 0, 15, 0, 0}, hopeless), 8.0, 0, 0.0,
                                  scratch, plan, evaluations));
  EXPECT_EQ(plan.cost, 7.0);
  EXPECT_EQ(evaluations, 0);
}

TEST(SafeDefault, BrakingAfterThePlansFirstPointsKeepsThemAndStopsFromThere) {
  const auto c = context_at({0, 1.25, 0, 15, 0, 0}, {});
  PlannerScratch scratch;
  const std::vector<Controls> hold(3);
  brake_after(c, hold, 0, 8.0, scratch);
  const auto plan = scratch.checked;
  brake_after(c, hold, 3, 8.0, scratch);
  ASSERT_EQ(scratch.checked.size(), plan.size());
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(scratch.checked[i].state.x, plan[i].state.x);
  EXPECT_LT(scratch.checked[3].state.speed, plan[3].state.speed);
  // Braking from point 3 (0.21 s in) is 0.21 s behind braking now.
  brake_after(c, hold, 0, 8.0, scratch);
  std::vector<Controls> now;
  brake_straight(c, 8.0, now);
  std::vector<TrajectoryPoint> braking_now;
  predict(c.start, now, Prediction{}, 0.0, braking_now);
  brake_after(c, hold, 3, 8.0, scratch);
  EXPECT_GT(scratch.checked.back().state.x, braking_now.back().state.x);
  EXPECT_GT(scratch.checked.back().state.speed, braking_now.back().state.speed);
}

TEST(SafeDefault, LookingAheadCatchesAPlanThatGivesTheSafeDefaultUp) {
  // A car crossing the road at x = 22, 10 m/s across, reaches the lane at about 1.5 s.
  // Accelerating at 2 m/s^2 from 15 m/s is past it by then; braking straight now stops
  // short of its path; braking once 8 points (0.56 s) of the plan are driven does neither.
  const Track crossing = test::hdv_at({22, -17.5, 1.5707963267948966, 10, 0, 0});
  const std::vector<cost::Opponent> opp{{&crossing, 1.0, 1.0, Source::kHdv}};
  const auto c = context_at({0, 1.25, 0, 15, 2.0, 0}, opp);
  PlannerScratch scratch;
  int evaluations = 0;
  Plan plan{std::vector<Controls>(3), 1.0};
  EXPECT_FALSE(apply_safe_default(c, 8.0, 0, 0.0, scratch, plan, evaluations));
  EXPECT_FALSE(apply_safe_default(c, 8.0, 1, 0.0, scratch, plan, evaluations));
  EXPECT_TRUE(apply_safe_default(c, 8.0, 8, 0.0, scratch, plan, evaluations));
  EXPECT_NE(plan.controls, std::vector<Controls>(3));
}

}  // namespace
}  // namespace dvp::sim
