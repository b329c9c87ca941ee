#include "dvp/render/frame.hpp"

#include <gtest/gtest.h>

#include "dvp/base/error.hpp"
#include "dvp/render/cairo_backend.hpp"
#include "dvp/render/compose.hpp"
#include "test_runs.hpp"

namespace dvp::render {
namespace {

using testing::two_mev_run;

TEST(RenderFrame, IsComposeThenBackend) {
  const auto run = two_mev_run();
  FrameOptions o;
  o.width_px = 800;
  o.height_px = 300;
  const image::Image img = render_frame(run, 2, o);
  const Scene scene = compose(run, 2, style_for(o));
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, scene.height_px);  // the fitted window's height, at most 300
  EXPECT_LE(img.height, 300);
  EXPECT_TRUE(img == draw_cairo(scene));
  const image::Image gl = render_frame(run, 2, o, Backend::kGl);
  EXPECT_EQ(gl.width, 800);
  EXPECT_EQ(gl.rgba.size(), 800u * static_cast<std::size_t>(scene.height_px) * 4u);
}

TEST(RenderFrame, ViewOptionIsHonoured) {
  const auto run = two_mev_run();
  FrameOptions o;
  o.view = record::View{100.0, 140.0, 0.0, 7.5};  // empty stretch of road: no vehicles
  const image::Image far = render_frame(run, 0, o);
  o.view.reset();
  EXPECT_FALSE(far == render_frame(run, 0, o));
}

TEST(RenderFrame, BadStepOrSizeIsAnInputError) {
  const auto run = two_mev_run(4);
  EXPECT_THROW(render_frame(run, 7, {}), InputError);
  FrameOptions o;
  o.width_px = 0;
  EXPECT_THROW(render_frame(run, 0, o), InputError);
}

}  // namespace
}  // namespace dvp::render
