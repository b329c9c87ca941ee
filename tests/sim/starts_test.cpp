#include "starts.hpp"

#include <gtest/gtest.h>

#include "dvp/record/scenario.hpp"

namespace dvp::sim {
namespace {

cost::CostContext context_at(double y, double speed, double phase_s = 0.0) {
  cost::CostContext c;
  c.start = {0.0, y, 0.0, speed, 0.0, 0.0};
  c.phase_s = phase_s;
  c.road = Road{3, 2.5};
  c.weights = default_weights();
  return c;
}

TEST(Starts, BrakingStraightReachesItsDecelerationByTheEndOfTheFirstBlock) {
  const auto c = context_at(1.25, 15.0);
  std::vector<Controls> blocks;
  brake_straight(c, 8.0, blocks);
  std::vector<TrajectoryPoint> points;
  predict(c.start, blocks, c.prediction, c.phase_s, points);
  EXPECT_NEAR(points[static_cast<std::size_t>(c.prediction.decimation - 1)].state.accel, -8.0,
              1e-9);
  for (const auto& p : points) EXPECT_DOUBLE_EQ(p.state.y, 1.25);
}

TEST(Starts, ASwerveEndsOnTheTargetLaneCentre) {
  for (const double speed : {8.0, 15.0}) {
    for (const double phase : {0.0, 0.28}) {
      const auto c = context_at(1.25, speed, phase);
      std::vector<TrajectoryPoint> points;
      std::vector<Controls> blocks;
      brake_and_swerve(c, 5.0, 3.75, 4.0, points, blocks);
      predict(c.start, blocks, c.prediction, c.phase_s, points);
      EXPECT_NEAR(points.back().state.y, 3.75, 0.1) << speed << " m/s, phase " << phase;
      EXPECT_GT(blocks[0].yaw_accel, 0.0);
    }
  }
}

TEST(Starts, OneSwervePerAdjacentLaneOnly) {
  std::vector<TrajectoryPoint> points;
  Starts starts;
  manoeuvre_starts(context_at(1.25, 10.0), points, starts);  // lane 0: only lane 1 beside it
  EXPECT_EQ(starts.size, 3u);
  EXPECT_EQ(starts.steer[2], +1.0);
  manoeuvre_starts(context_at(3.75, 10.0), points, starts);  // the middle lane: both
  ASSERT_EQ(starts.size, 4u);
  EXPECT_EQ(starts.steer[2], +1.0);
  EXPECT_EQ(starts.steer[3], -1.0);
  EXPECT_LT(starts.blocks[3][0].yaw_accel, 0.0);
}

}  // namespace
}  // namespace dvp::sim
