// bench/optimality_search: the reference search of the optimality-gap benchmark.
#include "optimality_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dvp/record/scenario.hpp"
#include "simulation.hpp"

namespace dvp::bench {
namespace {

using record::Controls;
using record::VehicleState;
using sim::PlanInput;
namespace cost = sim::cost;

// M1 at 15 m/s in lane 1 of three, an obstacle `ahead` m in front in the same lane.
struct Obstacle {
  sim::Track track;
  std::vector<cost::Opponent> opponents;
  std::vector<Controls> warm = std::vector<Controls>(3);
  explicit Obstacle(double ahead) {
    sim::predict_hdv({ahead, 3.75, 0, 0, 0, 0}, 0.04, record::Prediction{}, track);
    track.half_length_m = 2.0;
    track.half_width_m = 0.9;
    const record::Weights w = record::default_weights();
    opponents.push_back({&track, w.overlap_hdv, w.collision_hdv});
  }
  PlanInput input() const {
    return PlanInput{{"M1", record::VehicleKind::kMev, 4.0, 1.8},
                     {0, 3.75, 0, 15, 0, 0},
                     0.0,
                     record::Prediction{},
                     record::Road{3, 2.5},
                     record::default_weights(),
                     opponents,
                     opponents,
                     warm,
                     warm};
  }
};

TEST(OptimalitySearch, RandomControlsStayWithinTheirRanges) {
  const Obstacle o(22.0);
  const PlanInput in = o.input();
  const record::PlannerSettings s = record::default_planner();
  const auto context = context_for(in, s, PlanMode::kPlanned);
  const ControlRange range = control_range(context);
  ASSERT_EQ(range.jerk.size(), 3u);
  dvp::SplitMix64 rng(7);
  std::vector<Controls> c;
  std::vector<double> most_jerk(3, 0.0), most_yaw(3, 0.0);
  for (int i = 0; i < 20000; ++i) {
    random_controls(rng, range, s, c);
    ASSERT_EQ(c.size(), 3u);
    for (std::size_t b = 0; b < c.size(); ++b) {
      ASSERT_LE(std::abs(c[b].jerk), range.jerk[b] * s.jerk_unit);
      ASSERT_LE(std::abs(c[b].yaw_accel), range.yaw[b] * s.yaw_accel_unit);
      most_jerk[b] = std::max(most_jerk[b], std::abs(c[b].jerk) / (range.jerk[b] * s.jerk_unit));
      most_yaw[b] =
          std::max(most_yaw[b], std::abs(c[b].yaw_accel) / (range.yaw[b] * s.yaw_accel_unit));
    }
  }
  for (std::size_t b = 0; b < 3; ++b) {  // and they reach both ends
    EXPECT_GT(most_jerk[b], 0.99);
    EXPECT_GT(most_yaw[b], 0.99);
  }
  // The same key draws the same sequence.
  dvp::SplitMix64 a(11), b(11);
  std::vector<Controls> ca, cb;
  random_controls(a, range, s, ca);
  random_controls(b, range, s, cb);
  EXPECT_EQ(ca, cb);
}

TEST(OptimalitySearch, ControlRangeCoversWhatTwiddleReachesAndAShortFirstBlock) {
  const Obstacle o(22.0);
  PlanInput in = o.input();
  const record::PlannerSettings s = record::default_planner();
  const auto full = control_range(context_for(in, s, PlanMode::kPlanned));
  for (std::size_t b = 0; b < full.jerk.size(); ++b) {
    EXPECT_DOUBLE_EQ(full.jerk[b], kJerkFloorUnits);
    EXPECT_DOUBLE_EQ(full.yaw[b], kYawFloorUnits);
  }
  const std::vector<double> cover_jerk{1.0, 20.0}, cover_yaw{9.0};
  const auto covered = control_range(context_for(in, s, PlanMode::kPlanned), cover_jerk, cover_yaw);
  EXPECT_DOUBLE_EQ(covered.jerk[1], 20.0);
  EXPECT_DOUBLE_EQ(covered.yaw[0], 9.0);
  EXPECT_DOUBLE_EQ(covered.jerk[0], kJerkFloorUnits);
  // One prediction step left of the current period: block 0 is 8 times shorter.
  const record::Prediction p;
  in.phase_s = p.block_s() - p.dt_s;
  const auto late = control_range(context_for(in, s, PlanMode::kPlanned));
  EXPECT_NEAR(late.jerk[0], kJerkFloorUnits * p.decimation, 1e-9);
  EXPECT_NEAR(late.yaw[0], kYawFloorUnits * p.decimation, 1e-9);
  EXPECT_EQ(late.jerk.size(), static_cast<std::size_t>(p.blocks_touched(in.phase_s)));
}

TEST(OptimalitySearch, SwerveEndsOnTheAdjacentLanesCentre) {
  const Obstacle o(22.0);
  const auto context = context_for(o.input(), record::default_planner(), PlanMode::kPlanned);
  const std::vector<double> shape{1, -1, 0, 0};
  std::vector<Controls> c;
  std::vector<sim::TrajectoryPoint> points;
  for (const double target : {1.25, 6.25}) {
    const double a = swerve_amplitude(context, 2.0, shape, target, 4.0);
    EXPECT_EQ(a > 0.0, target > 3.75);
    brake_and_swerve(context, 2.0, shape, a, c);
    sim::predict(context.start, c, context.prediction, context.phase_s, points);
    EXPECT_NEAR(points.back().state.y, target, 1e-6);
  }
  // Hold, 11 brakings, and per adjacent lane 3 shapes x 5 decelerations x 3 scales.
  EXPECT_EQ(structured_candidates(context).size(), 1u + 11u + 2u * 3u * 5u * 3u);
}

TEST(OptimalitySearch, ReferenceIsNeverWorseThanThePlannersAnswerAndIsATrueCost) {
  const record::PlannerSettings s = record::default_planner();
  for (const double ahead : {12.0, 22.0, 60.0}) {
    const Obstacle o(ahead);
    const PlanInput in = o.input();
    sim::PlannerScratch ps;
    const sim::PlanResult plan = sim::plan_update(in, s, ps);
    for (const PlanMode mode : {PlanMode::kPlanned, PlanMode::kDesired}) {
      const sim::Plan& mine = mode == PlanMode::kPlanned ? plan.planned : plan.desired;
      const auto context = context_for(in, s, mode);
      SearchOptions options;
      options.random = 500;
      options.key = 3;
      cost::CostScratch scratch;
      const SearchResult r =
          reference_search(context, s, mine.controls, {}, control_range(context), options, scratch);
      // The same context as plan_update's: the planner's answer costs what it said.
      EXPECT_EQ(r.planner_cost, mine.cost) << ahead;
      EXPECT_LE(r.cost, mine.cost) << ahead;
      EXPECT_GE(gap_ratio(mine.cost, r.cost), 1.0);
      cost::CostScratch fresh;
      cost::begin(context, fresh);
      EXPECT_EQ(cost::total(context, r.controls, fresh), r.cost) << ahead;
      // A poor answer (drive on, into the obstacle when it is near) is improved on.
      const std::vector<Controls> on(mine.controls.size());
      const SearchResult worse =
          reference_search(context, s, on, {}, control_range(context), options, scratch);
      EXPECT_LE(worse.cost, worse.planner_cost);
      if (ahead < 30.0) {
        EXPECT_LT(worse.cost, 0.5 * worse.planner_cost) << ahead;
      }
    }
  }
}

TEST(OptimalitySearch, PlanningStateOutlivesTheSimulationStep) {
  const record::Scenario sc =
      record::load_scenario(DVP_SOURCE_DIR "/scenarios/fig4_five_mevs.toml");
  sim::Simulation simulation(sc);
  std::vector<record::CollisionRecord> collisions;
  for (int k = 0; k < 25; ++k) {
    simulation.prepare();
    simulation.plan(1);
    simulation.record();
    simulation.commit(collisions);
  }
  simulation.prepare();
  simulation.plan(1);
  const PlanningState state(simulation.plan_input(2));
  const sim::PlanResult loop = simulation.result(2);
  EXPECT_FALSE(state.input().planned_opponents.empty());
  // Three more steps overwrite every track and list the input pointed at.
  for (int k = 0; k < 3; ++k) {
    simulation.record();
    simulation.commit(collisions);
    simulation.prepare();
    simulation.plan(1);
  }
  sim::PlannerScratch scratch;
  const sim::PlanResult again = sim::plan_update(state.input(), sc.planner, scratch);
  EXPECT_EQ(again.planned.cost, loop.planned.cost);
  EXPECT_EQ(again.desired.cost, loop.desired.cost);
  EXPECT_EQ(again.planned.controls, loop.planned.controls);
  EXPECT_EQ(again.evaluations, loop.evaluations);
}

TEST(OptimalitySearch, GapRatioShiftsNearZeroCostsAndQuantilesInterpolate) {
  EXPECT_DOUBLE_EQ(gap_ratio(6.0, 3.0), 2.0);
  EXPECT_DOUBLE_EQ(gap_ratio(0.5, 0.0), 1.5);  // (0.5 + 1) / (0 + 1)
  EXPECT_TRUE(shifted_ratio(0.99));
  EXPECT_FALSE(shifted_ratio(1.0));
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

}  // namespace
}  // namespace dvp::bench
