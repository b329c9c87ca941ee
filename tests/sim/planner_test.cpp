#include "planner.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "dvp/record/geometry.hpp"
#include "dvp/record/scenario.hpp"
#include "test_util.hpp"

namespace dvp::sim {
namespace {

PlanInput input_at(const VehicleState& s, std::span<const cost::Opponent> planned,
                   std::span<const cost::Opponent> desired, std::span<const Controls> warm) {
  return PlanInput{{"M1", VehicleKind::kMev, 4.0, 1.8},
                   s,
                   0.0,
                   Prediction{},
                   Road{3, 2.5},
                   default_weights(),
                   planned,
                   desired,
                   warm,
                   warm};
}

TEST(Planner, FreeRoadStaysStraightAtSpeed) {
  const std::vector<Controls> warm(3);
  PlannerScratch scratch;
  const auto r =
      plan_update(input_at({0, 1.25, 0, 15, 0, 0}, {}, {}, warm), default_planner(), scratch);
  for (const auto& c : r.planned.controls) {
    EXPECT_NEAR(c.jerk, 0.0, 0.1);
    EXPECT_NEAR(c.yaw_accel, 0.0, 0.05);
  }
  EXPECT_LT(r.planned.cost, 1.0);
  // Converged: four Twiddle runs (two modes, two hints), none stopped by its budget.
  EXPECT_LT(r.evaluations, default_planner().max_evaluations);
}

TEST(Planner, AvoidsAStationaryObstacleAhead) {
  Track obstacle;
  predict_hdv({22, 1.25, 0, 0, 0, 0}, 0.04, Prediction{}, obstacle);
  obstacle.half_length_m = 2.0;
  obstacle.half_width_m = 0.9;
  const Weights w = default_weights();
  const std::vector<cost::Opponent> opp{{&obstacle, w.overlap_hdv, w.collision_hdv}};
  const std::vector<Controls> warm(3);
  PlannerScratch scratch;
  const auto r =
      plan_update(input_at({0, 1.25, 0, 15, 0, 0}, opp, opp, warm), default_planner(), scratch);
  std::vector<TrajectoryPoint> pts;
  predict({0, 1.25, 0, 15, 0, 0}, r.planned.controls, Prediction{}, 0.0, pts);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_FALSE(boxes_overlap({{pts[i].state.x, pts[i].state.y}, pts[i].state.heading, 2.0, 0.9},
                               {{22, 1.25}, 0, 2.0, 0.9}))
        << "point " << i;
  }
}

TEST(Planner, DesiredIgnoresOtherMevsPlannedTrajectories) {
  // Another MEV's planned trajectory right across M1's path: planned mode sees it,
  // desired mode (II.A) does not, so desired equals the plan on a free road.
  Track other = test::track_of(std::vector<VehicleState>(23, VehicleState{10, 1.25, 0, 0, 0, 0}));
  const Weights w = default_weights();
  const std::vector<cost::Opponent> planned{{&other, w.overlap_planned, w.collision_mev}};
  const std::vector<Controls> warm(3);
  PlannerScratch scratch;
  const auto with =
      plan_update(input_at({0, 1.25, 0, 15, 0, 0}, planned, {}, warm), default_planner(), scratch);
  const auto without =
      plan_update(input_at({0, 1.25, 0, 15, 0, 0}, {}, {}, warm), default_planner(), scratch);
  EXPECT_EQ(with.desired.controls, without.desired.controls);
  EXPECT_NE(with.planned.controls, without.planned.controls);
  EXPECT_GT(with.planned.cost, with.desired.cost);
  EXPECT_GT(with.importance, 0.0);
}

// One scratch per worker plans any MEV: a scratch that planned another
// vehicle, with more opponents and other blocks, gives the same bits as a fresh one.
TEST(Planner, ResultsDoNotDependOnWhatTheScratchHeld) {
  const Weights w = default_weights();
  std::vector<Track> tracks;
  for (int k = 0; k < 4; ++k)
    tracks.push_back(test::hdv_at({14.0 + 6.0 * k, 1.25 + 2.5 * (k % 3), 0, 3, 0, 0}));
  std::vector<cost::Opponent> many, few;
  for (const auto& t : tracks) many.push_back({&t, w.overlap_hdv, w.collision_hdv});
  few.push_back(many[1]);
  const std::vector<Controls> warm(3), other_warm{{1.0, 0.2}, {-0.5, 0.0}, {0.0, -0.1}};
  const auto a = input_at({0, 1.25, 0, 15, 0, 0}, few, few, warm);
  const auto b = input_at({-5, 3.75, 0.05, 12, 0.5, 0}, many, many, other_warm);
  PlannerScratch fresh, used;
  const auto want = plan_update(a, default_planner(), fresh);
  plan_update(b, default_planner(), used);
  const auto got = plan_update(a, default_planner(), used);
  EXPECT_EQ(got.planned.controls, want.planned.controls);
  EXPECT_EQ(got.desired.controls, want.desired.controls);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(got.planned.cost),
            std::bit_cast<std::uint64_t>(want.planned.cost));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(got.importance),
            std::bit_cast<std::uint64_t>(want.importance));
  EXPECT_EQ(got.evaluations, want.evaluations);
}

// The brake start brakes straight, reaching the deceleration and a zero yaw
// rate by the end of the current control period, then holds both.
TEST(Planner, BrakeStraightReachesTheDecelerationAndStopsTurning) {
  const Prediction p;
  const double phase = 0.2;  // into the current period: 0.36 s of it left
  const cost::CostContext c{
      {0, 1.25, 0.02, 10, 0.5, 0.1}, phase, 4.0, 1.8, p, Road{3, 2.5}, default_weights(), {}};
  std::vector<Controls> blocks;
  brake_straight(c, 8.0, blocks);
  ASSERT_EQ(blocks.size(), static_cast<std::size_t>(p.blocks_touched(phase)));
  std::vector<TrajectoryPoint> pts;
  predict(c.start, blocks, p, phase, pts);
  int i = 0;
  while (p.block_of(phase, i) == 0) ++i;
  EXPECT_NEAR(pts[static_cast<std::size_t>(i - 1)].state.accel, -8.0, 1e-9);
  EXPECT_NEAR(pts[static_cast<std::size_t>(i - 1)].state.yaw_rate, 0.0, 1e-12);
  for (std::size_t b = 1; b < blocks.size(); ++b) EXPECT_EQ(blocks[b], Controls{});
  EXPECT_EQ(pts.back().state.speed, 0.0);  // 10 m/s at 8 m/s^2 stops within 1.61 s
}

// The third run only adds a candidate: where the two runs found a way round, it costs
// one evaluation and changes nothing; where they settle on a crash, it finds braking.
TEST(Planner, TheBrakeStartRunsOnlyWhenBrakingIsCheaper) {
  const Weights w = default_weights();
  const Track obstacle = test::hdv_at({20, 1.25, 0, 0, 0, 0});
  const Track beside = test::hdv_at({8, 3.75, 0, 12, 0, 0});
  const std::vector<cost::Opponent> opp{{&obstacle, w.overlap_hdv, w.collision_hdv},
                                        {&beside, w.overlap_hdv, w.collision_hdv}};
  const std::vector<Controls> warm(3);
  PlannerSettings two = default_planner(), three = default_planner();
  two.brake_start_decel = 0.0;
  three.brake_start_decel = 8.0;
  PlannerScratch scratch;
  const auto in = input_at({0, 1.25, 0, 14, 0, 0}, opp, opp, warm);
  const auto a = plan_update(in, two, scratch);
  const auto b = plan_update(in, three, scratch);
  EXPECT_EQ(b.planned.controls, a.planned.controls);
  EXPECT_EQ(b.evaluations, a.evaluations + 2);  // one per mode
  // Boxed in: the lane beside is taken all along, so swerving is no way out.
  const Track alongside = test::hdv_at({2, 3.75, 0, 14, 0, 0});
  const std::vector<cost::Opponent> boxed{{&obstacle, w.overlap_hdv, w.collision_hdv},
                                          {&alongside, w.overlap_hdv, w.collision_hdv}};
  const auto in2 = input_at({0, 1.25, 0, 14, 0, 0}, boxed, boxed, warm);
  const auto c = plan_update(in2, two, scratch);
  const auto d = plan_update(in2, three, scratch);
  EXPECT_LT(d.planned.cost, c.planned.cost);
  std::vector<TrajectoryPoint> pts;
  predict(in2.state, d.planned.controls, Prediction{}, 0.0, pts);
  for (const auto& p : pts) {
    EXPECT_FALSE(boxes_overlap({{p.state.x, p.state.y}, p.state.heading, 2.0, 0.9},
                               {{20, 1.25}, 0, 2.0, 0.9}));
  }
}

}  // namespace
}  // namespace dvp::sim
