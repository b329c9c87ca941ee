#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "lane_keeping.hpp"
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

// lane_error against the division it stands in for, bit for bit, on both sides of
// every boundary and far off the road, for widths whose boundaries are not doubles.
TEST(CostLaneKeeping, LaneErrorIsTheDivisionsBitForBit) {
  for (const Road road : {Road{3, 2.5}, Road{6, 3.7}, Road{16, 1.1}, Road{5, 10.0 / 3.0},
                          Road{1, 3.0}, Road{2, 2.9}}) {
    const LaneCentres lanes = lane_centres(road);
    auto check = [&](double y) {
      const double expected = y - road.lane_centre_m(road.lane_at(y));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(lane_error(lanes, y)),
                std::bit_cast<std::uint64_t>(expected))
          << road.lanes << " lanes of " << road.lane_width_m << " m, y " << y;
    };
    for (int k = 0; k <= road.lanes; ++k) {
      const double boundary = k * road.lane_width_m;
      double below = boundary, above = boundary;
      for (int ulp = 0; ulp < 8; ++ulp) {
        check(below);
        check(above);
        below = std::nextafter(below, -1e9);
        above = std::nextafter(above, 1e9);
      }
      check(boundary + road.lane_width_m / 2);
    }
    for (const double y :
         {0.0, -0.0, -1.0, -1e5, 1e5, road.y_max_m() + 0.5, std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()}) {
      check(y);
    }
  }
}

}  // namespace
}  // namespace dvp::sim::cost
