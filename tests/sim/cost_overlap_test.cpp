#include <gtest/gtest.h>

#include "overlap.hpp"
#include "test_util.hpp"

namespace dvp::sim::cost {
namespace {
using test::at;
using test::track_of;

TEST(CostOverlap, SumsReciprocalSquaredDistanceWithMaxHold) {
  // Distances 2, 1, 2 m: raw 1/4, 1, 1/4; the max-hold keeps 1 for the last point.
  const std::vector<TrajectoryPoint> own{at(0, 0), at(0, 0), at(0, 0)};
  const Track other = track_of({{2, 0, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0}, {2, 0, 0, 0, 0, 0}});
  EXPECT_DOUBLE_EQ(overlap(own, other, 10.0, {0.5, 12.0, 2.2}), 10.0 * (0.25 + 1.0 + 1.0));
}

TEST(CostOverlap, EpsilonFloorsTheDistance) {
  const std::vector<TrajectoryPoint> own{at(0, 0)};
  const Track other = track_of({{0, 0, 0, 0, 0, 0}});
  EXPECT_DOUBLE_EQ(overlap(own, other, 1.0, {0.5, 12.0, 2.2}), 4.0);
}

TEST(CostOverlap, ZeroBeyondDistanceOrLateralThreshold) {
  const std::vector<TrajectoryPoint> own{at(0, 0), at(0, 0)};
  const Track far = track_of({{13, 0, 0, 0, 0, 0}, {13, 0, 0, 0, 0, 0}});
  const Track beside = track_of({{0, 2.5, 0, 0, 0, 0}, {0, 2.5, 0, 0, 0, 0}});
  EXPECT_EQ(overlap(own, far, 1.0, {0.5, 12.0, 2.2}), 0.0);
  EXPECT_EQ(overlap(own, beside, 1.0, {0.5, 12.0, 2.2}), 0.0);
}

}  // namespace
}  // namespace dvp::sim::cost
