// The stickiness term (IV.C.2's memory of the previous step's choice), by hand,
// and as total() sums it.
#include <gtest/gtest.h>

#include "stickiness.hpp"
#include "test_util.hpp"
#include "total.hpp"

namespace dvp::sim::cost {
namespace {
using test::at;

TEST(CostStickiness, WeightTimesSquaredDistanceToThePreviousPlanAtTheSameTimes) {
  const Track previous =
      test::track_of({{0, 1.25, 0, 0, 0, 0}, {1, 1.25, 0, 0, 0, 0}, {2, 1.25, 0, 0, 0, 0}});
  const std::vector pts{at(0, 1.25), at(1.5, 1.25), at(2, 3.25)};
  EXPECT_DOUBLE_EQ(stickiness(pts, previous, 3.0), 3.0 * (0.0 + 0.25 + 4.0));
  const std::vector same{at(0, 1.25), at(1, 1.25), at(2, 1.25)};
  EXPECT_EQ(stickiness(same, previous, 3.0), 0.0);
}

// total() adds weight * sum |p - q|^2 over every point, and with the weight at 0 (the
// paper's cost) its sum keeps its bits whatever the previous plan.
TEST(CostStickiness, TotalAddsTheTermOnlyWhenItsWeightIsOn) {
  CostContext c;
  c.start = {0, 1.25, 0, 10, 0, 0};
  c.weights = default_weights();
  std::vector<Controls> blocks(3, Controls{-2.0, 0.3});
  std::vector<TrajectoryPoint> pts;
  predict(c.start, blocks, c.prediction, 0.0, pts);
  // The previous plan: the same points moved 0.5 m sideways.
  Track previous;
  for (const auto& p : pts)
    previous.points.push_back(track_point({p.state.x, p.state.y + 0.5, 0, 0, 0, 0}));
  CostScratch s;
  begin(c, s);
  const double without = total(c, blocks, s);
  c.previous = &previous;
  begin(c, s);
  EXPECT_EQ(total(c, blocks, s), without);  // weight 0: off
  c.stickiness = 2.0;
  begin(c, s);
  const double expected = without + stickiness(pts, previous, 2.0);
  EXPECT_NEAR(total(c, blocks, s), expected, 1e-9 * expected);
  EXPECT_NEAR(stickiness(pts, previous, 2.0), 2.0 * 0.25 * static_cast<double>(pts.size()), 1e-9);
}

}  // namespace
}  // namespace dvp::sim::cost
