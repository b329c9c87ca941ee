#include <gtest/gtest.h>

#include "constraints.hpp"
#include "test_util.hpp"

namespace dvp::sim::cost {
namespace {

TEST(CostConstraints, FixedCostPerViolatingPoint) {
  auto ok = test::at(0, 0, 10);
  ok.state.accel = -10;  // limits themselves are allowed
  auto too_fast = ok;
  too_fast.state.accel = 2.5;
  auto too_hard = ok;
  too_hard.state.accel = -11;
  auto reversing = test::at(0, 0, -0.1);
  auto spinning = ok;
  spinning.state.yaw_rate = -5.5;
  auto everything = too_hard;  // breaking two limits at once still counts once
  everything.state.yaw_rate = 6;
  const std::vector pts{ok, too_fast, too_hard, reversing, spinning, everything};
  EXPECT_DOUBLE_EQ(constraints(pts, {2.0, 10.0, 0.0, 5.0}, 1e4), 5 * 1e4);
  EXPECT_EQ(constraints(std::vector{ok}, {2.0, 10.0, 0.0, 5.0}, 1e4), 0.0);
}

}  // namespace
}  // namespace dvp::sim::cost
