#include <gtest/gtest.h>

#include "importance.hpp"

namespace dvp::sim::cost {
namespace {

TEST(CostImportance, OneMinusCostRatio) {
  EXPECT_DOUBLE_EQ(importance(25.0, 100.0), 0.75);  // eq. (3)
  EXPECT_DOUBLE_EQ(importance(100.0, 100.0), 0.0);
}

TEST(CostImportance, ClampedToUnitInterval) {
  EXPECT_EQ(importance(150.0, 100.0), 0.0);  // desired dearer than planned
  EXPECT_EQ(importance(-5.0, 100.0), 1.0);
  EXPECT_EQ(importance(1.0, 0.0), 0.0);  // nothing to gain
}

}  // namespace
}  // namespace dvp::sim::cost
