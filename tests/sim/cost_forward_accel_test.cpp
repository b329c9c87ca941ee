#include <gtest/gtest.h>

#include "forward_accel.hpp"
#include "test_util.hpp"

namespace dvp::sim::cost {
namespace {

TEST(CostForwardAccel, PenalisesAccelerationAlongTravelOnly) {  // eq. (5)
  auto accelerating = test::at(0, 0, 10);
  accelerating.state.accel = 2;
  auto braking = test::at(0, 0, 10);
  braking.state.accel = -5;
  auto standing = test::at(0, 0, 0);
  standing.state.accel = 1;
  EXPECT_DOUBLE_EQ(forward_accel(std::vector{accelerating, braking, standing}, 0.1), 0.1 * 20);
}

}  // namespace
}  // namespace dvp::sim::cost
