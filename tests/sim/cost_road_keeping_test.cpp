#include <gtest/gtest.h>

#include "road_keeping.hpp"
#include "test_util.hpp"

namespace dvp::sim::cost {
namespace {
using test::at;

TEST(CostRoadKeeping, ZeroWhileTheWidthFitsTheRoad) {
  const Road road{3, 2.5};  // y in [0, 7.5]; a 1.8 m car fits for y in [0.9, 6.6]
  EXPECT_EQ(road_keeping(std::vector{at(0, 0.9), at(0, 6.6), at(0, 3)}, road, 1.8, 1000), 0.0);
}

TEST(CostRoadKeeping, SquaredExcessBeyondTheLastTouchingY) {
  const Road road{3, 2.5};
  EXPECT_NEAR(road_keeping(std::vector{at(0, 0.4), at(0, 7.1)}, road, 1.8, 1000),
              1000 * (0.25 + 0.25), 1e-9);
}

}  // namespace
}  // namespace dvp::sim::cost
