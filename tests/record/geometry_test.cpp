#include "dvp/record/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace dvp::record {
namespace {

OrientedBox box(double x, double y, double heading = 0.0, double length = 4.0, double width = 2.0) {
  return {{x, y}, heading, length / 2, width / 2};
}

TEST(Geometry, OverlappingAlignedBoxes) { EXPECT_TRUE(boxes_overlap(box(0, 0), box(3.9, 0))); }

TEST(Geometry, TouchingEndToEndDoNotOverlap) {
  EXPECT_FALSE(boxes_overlap(box(0, 0), box(4.0, 0)));
  EXPECT_FALSE(boxes_overlap(box(0, 0), box(0, 2.0)));
}

TEST(Geometry, SeparatedBoxes) {
  EXPECT_FALSE(boxes_overlap(box(0, 0), box(10, 0)));
  EXPECT_FALSE(boxes_overlap(box(0, 0), box(0, 2.01)));
}

TEST(Geometry, RotatedFortyFiveDegrees) {
  // A 2x2 square turned 45 deg reaches sqrt(2) from its centre along x; a square at
  // x = 2.4 (its left edge at 1.4) misses it, one at 2.4 - 0.02 hits it.
  const double q = std::numbers::pi / 4;
  EXPECT_FALSE(boxes_overlap(box(0, 0, q, 2, 2), box(1.0 + std::sqrt(2.0) + 0.01, 0, 0, 2, 2)));
  EXPECT_TRUE(boxes_overlap(box(0, 0, q, 2, 2), box(1.0 + std::sqrt(2.0) - 0.01, 0, 0, 2, 2)));
}

TEST(Geometry, CornerGapFoundOnlyBySeparatingAxisOfRotatedBox) {
  // B, a 2x2 square turned 45 deg, sits on A's diagonal at (c, c). Along the diagonal
  // A reaches sqrt(2) and B's face is 1 from its centre, so they separate for
  // c >= 1 + 1/sqrt(2) = 1.707; on A's own axes (and by bounding circles) they still
  // overlap up to c = 2.414.
  const double q = std::numbers::pi / 4;
  EXPECT_FALSE(boxes_overlap(box(0, 0, 0, 2, 2), box(1.8, 1.8, q, 2, 2)));
  EXPECT_TRUE(boxes_overlap(box(0, 0, 0, 2, 2), box(1.65, 1.65, q, 2, 2)));
}

TEST(Geometry, OverlapIsSymmetric) {
  const auto a = box(0, 0, 0.3), b = box(3.0, 1.5, -0.7);
  EXPECT_EQ(boxes_overlap(a, b), boxes_overlap(b, a));
}

}  // namespace
}  // namespace dvp::record
