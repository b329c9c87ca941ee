#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "trajectory.hpp"

namespace dvp::sim {
namespace {

TEST(Prediction, ConstantSpeedPointsStartOneStepAhead) {
  std::vector<TrajectoryPoint> out;
  const std::vector<Controls> blocks(3);
  predict({0, 1.25, 0, 15, 0, 0}, blocks, Prediction{}, 0.0, out);
  ASSERT_EQ(out.size(), 23u);
  EXPECT_NEAR(out[0].state.x, 1.05, 1e-12);  // 15 m/s * 0.07 s, as in DESIGN's example
  EXPECT_NEAR(out[22].state.x, 15 * 23 * 0.07, 1e-9);
  EXPECT_DOUBLE_EQ(out[22].state.y, 1.25);
}

// The predicted vehicle halts as the simulated one does: a plan that brakes to a stop
// is not charged for reversing, and a halted vehicle does not turn on the spot.
TEST(Prediction, BrakingHoldsAtStandstill) {
  std::vector<TrajectoryPoint> out;
  const std::vector<Controls> blocks(3, Controls{0.0, 1.0});
  predict({0, 1.25, 0, 1.0, -5.0, 0}, blocks, Prediction{}, 0.0, out);
  for (const auto& p : out) EXPECT_GE(p.state.speed, 0.0);
  EXPECT_DOUBLE_EQ(out[22].state.speed, 0.0);
  EXPECT_DOUBLE_EQ(out[22].state.accel, 0.0);
  EXPECT_DOUBLE_EQ(out[22].state.yaw_rate, 0.0);
  EXPECT_DOUBLE_EQ(out[22].state.x, out[10].state.x);
  EXPECT_DOUBLE_EQ(out[22].state.heading, out[10].state.heading);
}

TEST(Prediction, ControlBlocksAreHeldForDecimationPoints) {
  std::vector<TrajectoryPoint> out;
  const std::vector<Controls> blocks{{1.0, 0.0}, {-2.0, 0.0}, {3.0, 0.0}};
  predict({}, blocks, Prediction{}, 0.0, out);
  for (int i = 0; i < 23; ++i)
    EXPECT_EQ(out[static_cast<std::size_t>(i)].controls.jerk,
              blocks[static_cast<std::size_t>(i / 8)].jerk)
        << i;
  // Jerk integrates into acceleration: 8 points of +1 m/s^3 over 0.07 s each.
  EXPECT_NEAR(out[7].state.accel, 8 * 0.07, 1e-12);
}

TEST(Prediction, ControlBlocksAreAnchoredToTheClock) {
  // 0.3 s into a 0.56 s period, the first block holds for the 0.26 s left of it: the
  // intervals starting at 0, 0.07, .., 0.21 s; the next block takes over at 0.28 s.
  const Prediction p;
  EXPECT_EQ(p.block_of(0.3, 3), 0);
  EXPECT_EQ(p.block_of(0.3, 4), 1);
  EXPECT_EQ(p.blocks_touched(0.0), 3);
  EXPECT_EQ(p.blocks_touched(0.3), 4);
  std::vector<TrajectoryPoint> out;
  const std::vector<Controls> blocks{{1, 0}, {2, 0}, {3, 0}, {4, 0}};
  predict({}, blocks, p, 0.3, out);
  EXPECT_EQ(out[3].controls.jerk, 1);
  EXPECT_EQ(out[4].controls.jerk, 2);
  EXPECT_EQ(out[22].controls.jerk, 4);
}

TEST(Prediction, HdvKeepsItsMotionAndIsAgedBySensingDelay) {
  Track t;
  predict_hdv({10, 3.75, 0, 20, 0, 0}, 0.04, Prediction{}, t);
  ASSERT_EQ(t.points.size(), 23u);
  EXPECT_NEAR(t.points[0].x, 10 + 20 * (0.04 + 0.07), 1e-9);
  EXPECT_NEAR(t.points[0].vx, 20, 1e-12);
}

TEST(Prediction, BroadcastIsResampledAtTheReceiversTimes) {
  // A broadcast made one step (0.04 s) ago at 10 m/s along x: its j-th state is at
  // 0.7 j. The receiver's point i is 0.04 + 0.07 (i + 1) after it.
  std::vector<VehicleState> b;
  for (int j = 0; j <= 23; ++j) b.push_back({0.7 * j, 1.0, 0.0, 10.0, 0.0, 0.0});
  Track t;
  resample_broadcast(b, 0.04, Prediction{}, t);
  for (int i = 0; i < 23; ++i)
    EXPECT_NEAR(t.points[static_cast<std::size_t>(i)].x, 10 * (0.04 + 0.07 * (i + 1)), 1e-9) << i;
}

// predict_from keeps cosines it has: after yaw steps made, undone and made
// again, every point's cosines are those of its heading, as a fresh prediction gives.
TEST(Prediction, PartialPredictionKeepsEachPointsCosinesRight) {
  const VehicleState start{0, 1.25, 0.02, 11, 0.3, 0.1};
  std::vector<Controls> blocks{{1, 0.2}, {-2, -0.4}, {0, 0.3}, {3, 0}, {0, -0.2}, {1, 0.1}};
  std::vector<TrajectoryPoint> kept, fresh;
  predict(start, blocks, Prediction{}, 0.13, kept);
  std::vector<int> point_block;
  for (int i = 0; i < Prediction{}.points; ++i)
    point_block.push_back(Prediction{}.block_of(0.13, i));
  const std::vector<std::pair<std::size_t, double>> steps{
      {2, 0.5},  {2, 0.3},  {1, 1.0}, {1, -0.4}, {2, 0.5},
      {4, -0.9}, {4, -0.2}, {0, 0.0}, {4, -0.9}, {0, 0.2}};
  for (const auto& [b, yaw] : steps) {
    blocks[b].yaw_accel = yaw;
    int from = 0;
    while (from < Prediction{}.points && Prediction{}.block_of(0.13, from) < static_cast<int>(b))
      ++from;
    predict_from(start, blocks, point_block, Prediction{}.dt_s, static_cast<std::size_t>(from),
                 kept);
    predict(start, blocks, Prediction{}, 0.13, fresh);
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      ASSERT_EQ(kept[i].state.heading, fresh[i].state.heading) << i;
      ASSERT_EQ(kept[i].cos_h, std::cos(fresh[i].state.heading)) << "block " << b << " point " << i;
      ASSERT_EQ(kept[i].sin_h, std::sin(fresh[i].state.heading)) << "block " << b << " point " << i;
    }
  }
}

}  // namespace
}  // namespace dvp::sim
