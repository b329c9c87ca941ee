// Style::trail_s: each moving vehicle's path up to the step, in its colour, fading with
// age, under the bodies; none when off, none for a parked obstacle.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "dvp/render/compose.hpp"
#include "scene_items.hpp"
#include "test_runs.hpp"

namespace dvp::render {
namespace {

using testing::two_mev_run;

// The trail bands of the vehicle drawn in `colour` (each band at its own opacity).
std::vector<Polyline> trails_of(const Scene& s, Rgba colour) {
  std::vector<Polyline> out;
  for (const auto& p : testing::of<Polyline>(s, Role::kTrail)) {
    Rgba opaque = p.stroke.color;
    opaque.a = 255;
    if (opaque == colour) out.push_back(p);
  }
  return out;
}

TEST(Trail, OffDrawsNoTrail) {
  const Scene s = compose(two_mev_run(8), 7);
  EXPECT_TRUE(testing::of<Polyline>(s, Role::kTrail).empty());
}

TEST(Trail, FollowsEachMovingVehicleOverItsSecondsFadingWithAge) {
  const auto run = two_mev_run(12);  // steps 0.04 s apart, each MEV 0.6 m further on
  Style style;
  style.trail_s = 0.2;  // steps 6..11 at step 11
  const Scene s = compose(run, 11, style);
  std::size_t first_body = s.items.size(), last_trail = 0;
  for (std::size_t i = 0; i < s.items.size(); ++i) {
    if (const auto* b = std::get_if<Box>(&s.items[i]); b && b->role == Role::kVehicle)
      first_body = std::min(first_body, i);
    if (const auto* p = std::get_if<Polyline>(&s.items[i]); p && p->role == Role::kTrail)
      last_trail = i;
  }
  EXPECT_LT(last_trail, first_body);  // under the bodies
  for (int m = 0; m < 2; ++m) {
    const auto bands = trails_of(s, mev_colour(m));
    ASSERT_GE(bands.size(), 2u) << "M" << m + 1;
    // Oldest first, each band fainter than the next and ending where the next starts.
    std::vector<Vec2> path;
    for (std::size_t i = 0; i < bands.size(); ++i) {
      if (i + 1 < bands.size()) {
        EXPECT_LT(bands[i].stroke.color.a, bands[i + 1].stroke.color.a);
        EXPECT_EQ(bands[i].points.back().x, bands[i + 1].points.front().x);
      }
      for (const auto& p : bands[i].points)
        if (path.empty() || p.x != path.back().x) path.push_back(p);
    }
    EXPECT_EQ(path.size(), 6u);  // the centres at steps 6..11
    for (std::size_t i = 1; i < path.size(); ++i) EXPECT_GT(path[i].x, path[i - 1].x);
    // It ends at the vehicle, where its body is drawn now.
    for (const auto& item : s.items) {
      if (const auto* b = std::get_if<Box>(&item);
          b && b->role == Role::kVehicle && b->stroke && b->stroke->color == mev_colour(m)) {
        EXPECT_NEAR(path.back().x, b->centre.x, 1e-9);
        EXPECT_NEAR(path.back().y, b->centre.y, 1e-9);
      }
    }
  }
  // H1 is parked: no trail in its colour or any other beyond the two MEVs'.
  EXPECT_EQ(testing::of<Polyline>(s, Role::kTrail).size(),
            trails_of(s, mev_colour(0)).size() + trails_of(s, mev_colour(1)).size());
}

}  // namespace
}  // namespace dvp::render
