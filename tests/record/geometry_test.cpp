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

TEST(Geometry, VehicleBoxAndCorners) {
  VehicleSpec spec;
  spec.length_m = 4.0;
  spec.width_m = 2.0;
  const OrientedBox b = vehicle_box(spec, VehicleState{10.0, 5.0, std::numbers::pi / 2});
  EXPECT_EQ(b.half_length, 2.0);
  EXPECT_EQ(b.half_width, 1.0);
  // Turned to +y: the front left corner is at +y (front) and -x (left of +y).
  const auto c = corners(b);
  EXPECT_NEAR(c[0].x(), 9.0, 1e-12);
  EXPECT_NEAR(c[0].y(), 7.0, 1e-12);
  EXPECT_NEAR(c[2].x(), 11.0, 1e-12);
  EXPECT_NEAR(c[2].y(), 3.0, 1e-12);
}

TEST(Geometry, GapBetweenOutlines) {
  // 4 x 2 boxes: bumper to bumper 1 m apart, corner to corner 3-4-5, overlapping 0.
  EXPECT_NEAR(box_gap_m(box(0, 0, 0, 4, 2), box(5, 0, 0, 4, 2)), 1.0, 1e-12);
  EXPECT_NEAR(box_gap_m(box(0, 0, 0, 4, 2), box(7, 6, 0, 4, 2)), 5.0, 1e-12);
  EXPECT_EQ(box_gap_m(box(0, 0, 0, 4, 2), box(3, 1, 0, 4, 2)), 0.0);
  EXPECT_EQ(box_gap_m(box(0, 0, 0.3), box(3.0, 1.5, -0.7)),
            box_gap_m(box(3.0, 1.5, -0.7), box(0, 0, 0.3)));
}

}  // namespace
}  // namespace dvp::record
