#include "dvp/render/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dvp::render {
namespace {

double length(const std::vector<Vec2>& p) {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    l += std::hypot(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y);
  return l;
}

TEST(DashPolyline, SolidStrokeIsThePathItself) {
  const std::vector<Vec2> pts{{0, 0}, {10, 0}};
  const auto d = dash_polyline(pts, false, {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], pts);
}

TEST(DashPolyline, SplitsIntoOnLengths) {
  const auto d = dash_polyline({{0, 0}, {10, 0}}, false, {2.0, 3.0});
  ASSERT_EQ(d.size(), 2u);  // [0,2] and [5,7]; the next dash would start at 10
  EXPECT_DOUBLE_EQ(d[0].front().x, 0.0);
  EXPECT_DOUBLE_EQ(d[0].back().x, 2.0);
  EXPECT_DOUBLE_EQ(d[1].front().x, 5.0);
  EXPECT_DOUBLE_EQ(d[1].back().x, 7.0);
}

TEST(DashPolyline, DashesRunAroundCornersOfAClosedPath) {
  // Square of side 4, perimeter 16; 3 on 2 off -> dashes at 0-3, 5-8, 10-13, 15-16.
  const auto d = dash_polyline({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, true, {3.0, 2.0});
  ASSERT_EQ(d.size(), 4u);
  EXPECT_NEAR(length(d[0]), 3.0, 1e-12);
  EXPECT_NEAR(length(d[1]), 3.0, 1e-12);
  EXPECT_NEAR(length(d[2]), 3.0, 1e-12);
  EXPECT_NEAR(length(d[3]), 1.0, 1e-12);
  ASSERT_EQ(d[2].size(), 3u);  // (2,4) -> (0,4) -> (0,3): bends round the corner
  EXPECT_EQ(d[2][1], (Vec2{0, 4}));
  EXPECT_EQ(d[3].back(), (Vec2{0, 0}));  // closed: runs back to the start
}

}  // namespace
}  // namespace dvp::render
