// The remedies for IV.C.2's oscillation: the optimiser's start noise and the lane
// priority, as functions; the stickiness term has its own test (cost_stickiness_test).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "opponents.hpp"
#include "planner.hpp"

namespace dvp::sim {
namespace {

TEST(PlannerNoise, MovesEachVariableWithinItsBoundAndOnlyByItsKey) {
  PlannerSettings p = default_planner();
  p.noise = 0.2;
  const std::vector<Controls> start{{1.0, 0.1}, {-2.0, 0.0}, {0.0, -0.2}};
  std::vector<Controls> a, b, c;
  add_noise(start, p, 7, a);
  add_noise(start, p, 7, b);
  add_noise(start, p, 8, c);
  ASSERT_EQ(a.size(), start.size());
  bool moved = false, differs = false;
  for (std::size_t i = 0; i < start.size(); ++i) {
    EXPECT_LE(std::abs(a[i].jerk - start[i].jerk), 0.2 * p.jerk_unit);
    EXPECT_LE(std::abs(a[i].yaw_accel - start[i].yaw_accel), 0.2 * p.yaw_accel_unit);
    EXPECT_EQ(a[i].jerk, b[i].jerk);  // the same key draws the same noise
    EXPECT_EQ(a[i].yaw_accel, b[i].yaw_accel);
    moved = moved || a[i].jerk != start[i].jerk;
    differs = differs || a[i].jerk != c[i].jerk;
  }
  EXPECT_TRUE(moved);
  EXPECT_TRUE(differs);
}

// With noise on, two updates of the same situation under different keys (another step or
// vehicle) may plan differently; under the same key they plan the same bits.
TEST(PlannerNoise, TheSameKeyPlansTheSameBits) {
  PlannerSettings p = default_planner();
  p.noise = 0.3;
  const std::vector<Controls> warm(3);
  const VehicleSpec spec{"M1", VehicleKind::kMev, 4.0, 1.8};
  auto plan = [&](std::uint64_t key) {
    PlanInput in{spec,         {0, 1.25, 0, 15, 0, 0},
                 0.0,          Prediction{},
                 Road{3, 2.5}, default_weights(),
                 {},           {},
                 warm,         warm};
    in.noise_key = key;
    PlannerScratch s;
    return plan_update(in, p, s);
  };
  const auto one = plan(11), two = plan(11);
  EXPECT_EQ(one.planned.controls, two.planned.controls);
  const auto other = plan(12);
  EXPECT_NE(other.planned.controls, one.planned.controls);
}

TEST(LanePriority, TheSlowLaneGivesWayToHigherLanes) {
  EXPECT_EQ(cost::lane_priority_factor(0, 2, 3.0), 4.0);        // lane 0 yields to lane 2
  EXPECT_EQ(cost::lane_priority_factor(2, 0, 3.0), 1.0 / 4.0);  // lane 2 less to lane 0
  EXPECT_EQ(cost::lane_priority_factor(1, 1, 3.0), 1.0);
  EXPECT_EQ(cost::lane_priority_factor(0, 2, 0.0), 1.0);  // off
}

TEST(LanePriority, ScalesOnlyTheWeightsOfOtherMevsTrajectories) {
  Track hdv, p2, d2;
  Weights w;
  w.overlap_hdv = 1;
  w.overlap_planned = 3;
  w.collision_mev = 4;
  w.overlap_desired = 5;
  const std::vector<cost::Seen> seen{
      {VehicleKind::kMev, nullptr, nullptr, nullptr, 1.0, 0},  // self, in lane 0
      {VehicleKind::kHdv, &hdv, nullptr, nullptr, std::nullopt, 2},
      {VehicleKind::kMev, nullptr, &p2, &d2, 1.0, 2},
  };
  std::vector<cost::Opponent> planned, desired;
  cost::opponents_for(seen, 0, w, 1.0, planned, desired);
  ASSERT_EQ(planned.size(), 3u);
  EXPECT_EQ(planned[0].overlap_weight, 1);      // the HDV: unchanged
  EXPECT_EQ(planned[1].overlap_weight, 3 * 2);  // M2's plan, from a higher lane
  EXPECT_EQ(planned[1].collision_weight, 4 * 2);
  EXPECT_EQ(planned[2].overlap_weight, 5 * 2);  // and its desired one (K = 1)
  ASSERT_EQ(desired.size(), 2u);
  EXPECT_EQ(desired[0].overlap_weight, 1);
  EXPECT_EQ(desired[1].overlap_weight, 5 * 2);
}

}  // namespace
}  // namespace dvp::sim
