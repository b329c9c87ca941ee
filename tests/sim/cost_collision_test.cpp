#include <gtest/gtest.h>

#include "terms.hpp"
#include "test_util.hpp"

namespace dvp::sim::cost {
namespace {
using test::at;
using test::track_of;

TEST(CostCollision, SeverityIsRelativeSpeedSquaredPlusQuarterSlowerSpeedSquared) {
  // 15 m/s into a standing obstacle: 225 + 0; two cars 15 and 10 m/s the same way: 25 + 25.
  EXPECT_DOUBLE_EQ(collision_severity(15, 0, 0, 0), 225.0);
  EXPECT_DOUBLE_EQ(collision_severity(15, 0, 10, 0), 25.0 + 25.0);
}

TEST(CostCollision, CountedOnceAtTheFirstOverlap) {
  // Overlaps at points 1 and 2; the cost uses point 1's speeds only.
  const std::vector<TrajectoryPoint> own{at(0, 0, 15), at(18.5, 0, 12), at(19, 0, 5)};
  const Track obstacle = track_of({{22, 0, 0, 0, 0, 0}, {22, 0, 0, 0, 0, 0}, {22, 0, 0, 0, 0, 0}});
  EXPECT_DOUBLE_EQ(collision(own, 2.0, 0.9, obstacle, 10.0, 0.0), 10.0 * 144.0);
}

TEST(CostCollision, InflationCatchesNearMisses) {
  // Centres 4.2 m apart with 4 m long cars: a miss by 0.2 m, caught by a 0.3 m inflation.
  const std::vector<TrajectoryPoint> own{at(0, 0, 10)};
  const Track other = track_of({{4.2, 0, 0, 0, 0, 0}});
  EXPECT_EQ(collision(own, 2.0, 0.9, other, 1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(collision(own, 2.0, 0.9, other, 1.0, 0.3), 100.0);
}

TEST(CostCollision, ZeroWeightCostsNothing) {
  const std::vector<TrajectoryPoint> own{at(0, 0, 10)};
  EXPECT_EQ(collision(own, 2.0, 0.9, track_of({{0, 0, 0, 0, 0, 0}}), 0.0, 0.3), 0.0);
}

}  // namespace
}  // namespace dvp::sim::cost
