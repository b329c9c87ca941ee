#include <gtest/gtest.h>

#include <numbers>

#include "progress.hpp"
#include "test_util.hpp"

namespace dvp::sim::cost {
namespace {
using test::at;

TEST(CostProgress, PenalisesLossOfXSpeedPerSecond) {
  // vx 15 -> 14 -> 14.5 -> 13: losses 1 and 1.5 m/s, the gain is free.
  const std::vector pts{at(0, 0, 14), at(0, 0, 14.5), at(0, 0, 13)};
  EXPECT_DOUBLE_EQ(progress(pts, 15.0, 0.1, 2.0), 2.0 * 2.5 / 0.1);
}

TEST(CostProgress, TurningAwayFromXLosesProgressToo) {
  // Same speed, heading 60 deg: vx halves.
  const std::vector pts{at(0, 0, 10, std::numbers::pi / 3)};
  EXPECT_NEAR(progress(pts, 10.0, 0.1, 1.0), 5.0 / 0.1, 1e-9);
}

}  // namespace
}  // namespace dvp::sim::cost
