#include <gtest/gtest.h>

#include <numbers>

#include "progress.hpp"
#include "speed_deficit.hpp"
#include "test_util.hpp"

namespace dvp::sim::cost {
namespace {
using test::at;

TEST(CostSpeedDeficit, ChargesTheSquaredShortfallBelowCruise) {
  // Cruise 15 m/s: vx 15 costs nothing, 12 and 10 fall 3 and 5 short, 16 is free.
  const std::vector pts{at(0, 0, 15), at(0, 0, 12), at(0, 0, 10), at(0, 0, 16)};
  EXPECT_DOUBLE_EQ(speed_deficit(pts, 15.0, 0.5), 0.5 * (9.0 + 25.0));
}

TEST(CostSpeedDeficit, AStandingVehicleKeepsPayingWhileAMovingOneDoesNot) {
  // III.F alone charges only the loss of speed, so standing still is free; the deficit
  // is charged at every point for as long as the vehicle stands.
  const std::vector standing{at(0, 0, 0), at(0, 0, 0)};
  EXPECT_DOUBLE_EQ(progress(standing, 0.0, 0.1, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(speed_deficit(standing, 10.0, 1.0), 200.0);
}

TEST(CostSpeedDeficit, CountsOnlyTheSpeedAlongTheRoad) {
  // 10 m/s at 60 degrees makes 5 m/s along x: 5 short of 10.
  const std::vector pts{at(0, 0, 10, std::numbers::pi / 3)};
  EXPECT_NEAR(speed_deficit(pts, 10.0, 1.0), 25.0, 1e-9);
}

TEST(CostSpeedDeficit, NothingToKeepAtACruiseOfZero) {
  const std::vector pts{at(0, 0, 0), at(0, 0, 3)};
  EXPECT_DOUBLE_EQ(speed_deficit(pts, 0.0, 1.0), 0.0);
}

}  // namespace
}  // namespace dvp::sim::cost
