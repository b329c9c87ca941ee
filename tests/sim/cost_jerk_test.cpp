#include <gtest/gtest.h>

#include "jerk.hpp"
#include "test_util.hpp"

namespace dvp::sim::cost {
namespace {

std::vector<TrajectoryPoint> with_controls(std::vector<Controls> c) {
  std::vector<TrajectoryPoint> pts;
  for (auto ci : c) {
    auto p = test::at(0, 0);
    p.controls = ci;
    pts.push_back(p);
  }
  return pts;
}

TEST(CostJerk, LongitudinalIsWeightedSumOfSquaredJerk) {  // eq. (4)
  EXPECT_DOUBLE_EQ(long_jerk(with_controls({{2, 5}, {-3, 5}}), 0.5), 0.5 * (4 + 9));
}

TEST(CostJerk, LateralIsWeightedSumOfSquaredYawAcceleration) {  // eq. (6)
  EXPECT_DOUBLE_EQ(lat_jerk(with_controls({{2, 0.5}, {-3, -1}}), 2.0), 2.0 * (0.25 + 1));
}

}  // namespace
}  // namespace dvp::sim::cost
