#include "dvp/render/gl_backend.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/render/compose.hpp"
#include "test_runs.hpp"
#include "test_scenes.hpp"

namespace dvp::render {
namespace {

using namespace testing;

TEST(GlBackend, DrawsWithoutADisplay) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  const image::Image img = draw_gl(known_scene());
  EXPECT_EQ(img.width, 200);
  EXPECT_EQ(img.height, 100);
}

TEST(GlBackend, AFramebufferTheDriverCannotMakeIsOneInputError) {
  // 200x100 supersampled 200 times: 40000x20000, beyond any driver's renderbuffer limit.
  try {
    (void)draw_gl(known_scene(), GlOptions{200});
    ADD_FAILURE() << "a 40000x20000 framebuffer was accepted";
  } catch (const dvp::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(
                  "--backend gl: cannot make a 40000x20000 framebuffer (the driver's limit is ", 0),
              0u)
        << what;
  }
  // The thread's GL state is still usable for a frame of a possible size.
  expect_known_scene_pixels(draw_gl(known_scene()));
}

TEST(GlBackend, KnownPixelsHaveTheirColours) { expect_known_scene_pixels(draw_gl(known_scene())); }

TEST(GlBackend, EdgesAreAntialiased) {
  // A disc's rim has pixels strictly between the disc and background colours.
  const image::Image img = draw_gl(known_scene());
  int partial = 0;
  for (int x = 140; x < 180; ++x) {
    for (int y = 15; y < 50; ++y) {
      const Rgba p = at(img, x, y);
      if (p.r > kGreen.r + 10 && p.r < 245) ++partial;
    }
  }
  EXPECT_GT(partial, 20);
  // Without smooth edges or supersampling the rim is hard-edged.
  const image::Image hard = draw_gl(known_scene(), GlOptions{1, false});
  int hard_partial = 0;
  for (int x = 140; x < 180; ++x) {
    for (int y = 15; y < 50; ++y) {
      const Rgba p = at(hard, x, y);
      if (p.r > kGreen.r + 10 && p.r < 245) ++hard_partial;
    }
  }
  EXPECT_EQ(hard_partial, 0);
}

// The fragment shader's coverage: a pixel a straight edge cuts gets the share of it the
// shape covers (what Cairo gives it), along x and along y alike, and a disc's rim falls
// off over one pixel around its radius.
TEST(GlBackend, APixelAnEdgeCutsGetsTheShareItCovers) {
  Scene scene{40, 40, {255, 255, 255, 255}, {}};
  scene.items.push_back(FilledRect{{10.25, 5.0, 10.5, 20.5}, {0, 0, 0, 255}});
  const image::Image img = draw_gl(scene);
  const auto grey = [&](int x, int y) { return static_cast<int>(img.pixel(x, y)[0]); };
  EXPECT_NEAR(grey(10, 10), 64, 2);   // 0.75 of it black
  EXPECT_NEAR(grey(20, 10), 64, 2);   // [20, 20.75]
  EXPECT_NEAR(grey(15, 25), 128, 2);  // [25, 25.5]
  EXPECT_EQ(grey(15, 10), 0);
  EXPECT_EQ(grey(9, 10), 255);
  EXPECT_EQ(grey(21, 10), 255);
  EXPECT_EQ(grey(15, 4), 255);

  Scene round{40, 40, {255, 255, 255, 255}, {}};
  round.items.push_back(Circle{{20.0, 20.0}, 10.25, std::nullopt, Rgba{0, 0, 0, 255}});
  const image::Image disc = draw_gl(round);
  const auto rim = [&](int x, int y) { return static_cast<int>(disc.pixel(x, y)[0]); };
  EXPECT_EQ(rim(29, 20), 0);         // pixel centre (9.5, 0.5) from the disc's
  EXPECT_NEAR(rim(30, 20), 194, 2);  // (10.5, 0.5), 10.512 from it: 0.238 inside the rim
  EXPECT_NEAR(rim(20, 9), 194, 2);   // the same across
  EXPECT_EQ(rim(31, 20), 255);
}

TEST(GlBackend, SameFrameTwiceGivesIdenticalPixels) {
  const auto run = two_mev_run();
  const Scene scene = compose(run, 2);
  const image::Image a = draw_gl(scene);
  const image::Image b = draw_gl(scene);
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(draw_gl(compose(run, 0)) == a);
}

TEST(GlBackend, SizeChangesBetweenFramesAreHandled) {
  const auto run = two_mev_run();
  Style small;
  small.width_px = 320;
  small.height_px = 120;
  EXPECT_EQ(draw_gl(compose(run, 1, small)).width, 320);
  EXPECT_EQ(draw_gl(compose(run, 1)).width, 1600);
  EXPECT_EQ(draw_gl(compose(run, 1, small)).height, 120);
}

TEST(GlBackend, ThreadsDrawTheSamePixelsInParallel) {
  // Each thread gets its own context (reports/ may render frames concurrently).
  const Scene scene = compose(two_mev_run(), 2);
  const image::Image expected = draw_gl(scene);
  std::vector<image::Image> got(3);
  std::vector<std::thread> threads;
  for (auto& g : got) threads.emplace_back([&scene, &g] { g = draw_gl(scene); });
  for (auto& t : threads) t.join();
  for (const auto& g : got) EXPECT_TRUE(g == expected);
}

}  // namespace
}  // namespace dvp::render
