#include <gtest/gtest.h>

#include "terms.hpp"
#include "test_util.hpp"

namespace dvp::sim::cost {
namespace {
using test::at;

TEST(CostLaneKeeping, SquaredDistanceToNearestCentreWithNoPreferredLane) {
  const Road road{3, 2.5};  // centres 1.25, 3.75, 6.25
  const std::vector pts{at(0, 1.25), at(0, 3.75), at(0, 2.4), at(0, 6.0)};
  EXPECT_DOUBLE_EQ(lane_keeping(pts, road, 2.0), 2.0 * (0 + 0 + 1.15 * 1.15 + 0.25 * 0.25));
}

TEST(CostLaneKeeping, OffTheRoadMeasuresToTheOuterLane) {
  const Road road{3, 2.5};
  EXPECT_DOUBLE_EQ(lane_keeping(std::vector{at(0, -1.0)}, road, 1.0), 2.25 * 2.25);
}

}  // namespace
}  // namespace dvp::sim::cost
