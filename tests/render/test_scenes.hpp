#pragma once
// Hand-made scenes with pixels whose colour is known exactly, and small image checks
// shared by the backend tests.
#include <cmath>
#include <cstdint>
#include <string>

#include "dvp/image/image.hpp"
#include "dvp/render/scene.hpp"

namespace dvp::render::testing {

constexpr Rgba kRed{213, 94, 0, 255};
constexpr Rgba kBlue{0, 114, 178, 255};
constexpr Rgba kGreen{0, 158, 115, 255};
constexpr Rgba kWhite{255, 255, 255, 255};

// 200 x 100: a red rectangle (10..50, 10..50), a blue box turned 90 degrees centred at
// (100, 50) of length 60 (so it spans y 20..80) and width 20 (x 90..110), a green disc at
// (160, 30) radius 15, a black 4 px wide line at y = 90 from x 120 to 190, clipped to
// x < 150, and a text in the top-right corner.
inline Scene known_scene() {
  Scene s;
  s.width_px = 200;
  s.height_px = 100;
  s.items.push_back(FilledRect{{10, 10, 40, 40}, kRed, Role::kDecoration});
  s.items.push_back(
      Box{{100, 50}, 60, 20, std::acos(-1.0) / 2.0, kBlue, std::nullopt, Role::kVehicle});
  s.items.push_back(Circle{{160, 30}, 15, std::nullopt, kGreen, Role::kPlannedPoint});
  s.items.push_back(Clip{RectPx{0, 0, 150, 100}});
  s.items.push_back(
      Polyline{{{120, 90}, {190, 90}}, Stroke{{0, 0, 0, 255}, 4.0, {}}, false, Role::kRoadEdge});
  s.items.push_back(Clip{std::nullopt});
  s.items.push_back(Text{
      {195, 2}, "M1", 12.0, {0, 0, 0, 255}, HAlign::kRight, VAlign::kTop, Role::kVehicleLabel});
  return s;
}

inline Rgba at(const image::Image& img, int x, int y) {
  const std::uint8_t* p = img.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

inline ::testing::AssertionResult near_colour(const image::Image& img, int x, int y, Rgba want,
                                              int tol = 0) {
  const Rgba got = at(img, x, y);
  const int d = std::max({std::abs(got.r - want.r), std::abs(got.g - want.g),
                          std::abs(got.b - want.b), std::abs(got.a - want.a)});
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "pixel (" << x << "," << y << ") is (" << int(got.r) << "," << int(got.g) << ","
         << int(got.b) << "," << int(got.a) << "), expected (" << int(want.r) << "," << int(want.g)
         << "," << int(want.b) << "," << int(want.a) << ")";
}

// Dark pixels (any channel below 128) inside a rectangle: shows text was drawn.
inline int dark_pixels(const image::Image& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const Rgba p = at(img, x, y);
      if (p.r < 128 && p.g < 128 && p.b < 128) ++n;
    }
  }
  return n;
}

inline void expect_known_scene_pixels(const image::Image& img) {
  ASSERT_EQ(img.width, 200);
  ASSERT_EQ(img.height, 100);
  EXPECT_TRUE(near_colour(img, 2, 2, kWhite));
  EXPECT_TRUE(near_colour(img, 30, 30, kRed));
  EXPECT_TRUE(near_colour(img, 11, 11, kRed));
  EXPECT_TRUE(near_colour(img, 55, 30, kWhite));
  EXPECT_TRUE(near_colour(img, 100, 25, kBlue));  // the turned box is tall...
  EXPECT_TRUE(near_colour(img, 100, 75, kBlue));
  EXPECT_TRUE(near_colour(img, 80, 50, kWhite));  // ...and narrow
  EXPECT_TRUE(near_colour(img, 160, 30, kGreen));
  EXPECT_TRUE(near_colour(img, 160, 42, kGreen));
  EXPECT_TRUE(near_colour(img, 160, 48, kWhite));
  EXPECT_TRUE(near_colour(img, 135, 90, {0, 0, 0, 255}));  // line inside the clip
  EXPECT_TRUE(near_colour(img, 170, 90, kWhite));          // clipped away
  EXPECT_GT(dark_pixels(img, 170, 0, 200, 16), 10);        // "M1"
  EXPECT_EQ(dark_pixels(img, 0, 60, 60, 100), 0);
}

}  // namespace dvp::render::testing
