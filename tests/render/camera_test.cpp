// The camera (camera.hpp): follow moves smoothly at one scale and keeps every MEV in
// view; fit and fixed are one window; and the vehicles measured on Fig. 4 step 33.
#include "dvp/render/camera.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dvp/base/error.hpp"
#include "dvp/render/cairo_backend.hpp"
#include "dvp/render/hud.hpp"
#include "dvp/sim/simulator.hpp"
#include "test_runs.hpp"

namespace dvp::render {
namespace {

// M1 at 15 m/s, M2 braking from 15 m/s to a stop, an obstacle ahead: the MEVs drift
// apart by tens of metres, so a window that ignored one of them would lose it.
record::RunRecord diverging_run(int steps = 150) {
  record::RunRecord run = testing::two_mev_run(1);
  run.steps.clear();
  double x2 = 0.0, v2 = 15.0;
  for (int k = 0; k < steps; ++k) {
    record::StepRecord s;
    s.step = k;
    s.t_s = 0.04 * k;
    auto m1 = testing::mev("M1", 15.0 * 0.04 * k, 1.25);
    auto m2 = testing::mev("M2", x2, 3.75);
    m2.state.speed = v2;
    x2 += v2 * 0.04;
    v2 = std::max(0.0, v2 - 0.2);
    s.vehicles = {m1, m2, testing::hdv("H1", 60.0, 6.25, 0.0)};
    run.steps.push_back(s);
  }
  return run;
}

double max_step_motion(const record::RunRecord& run) {
  double out = 0.0;
  for (std::size_t k = 1; k < run.steps.size(); ++k) {
    for (std::size_t i = 0; i < run.steps[k].vehicles.size(); ++i) {
      out = std::max(
          out, std::abs(run.steps[k].vehicles[i].state.x - run.steps[k - 1].vehicles[i].state.x));
    }
  }
  return out;
}

Style frame_style(int width) {
  Style style;
  style.width_px = width;
  style.height_px = 480;
  style.readable_marks = true;
  style.hud = true;
  return style;
}

TEST(CameraTest, FollowHasOneScaleMovesNoFasterThanTheVehiclesAndKeepsEveryMevInView) {
  const auto run = diverging_run();
  const CameraShot shot = camera_shot(run, CameraMode::kFollow, frame_style(1280));
  ASSERT_EQ(shot.views.size(), run.steps.size());
  const double width_m = shot.views.front().x_max_m - shot.views.front().x_min_m;
  const double bound = max_step_motion(run) + 1e-9;
  for (std::size_t k = 0; k < shot.views.size(); ++k) {
    const auto& v = shot.views[k];
    EXPECT_NEAR(v.x_max_m - v.x_min_m, width_m, 1e-9) << "step " << k;  // no zoom pumping
    if (k > 0) {
      EXPECT_LE(std::abs(v.x_min_m - shot.views[k - 1].x_min_m), bound) << "step " << k;
    }
    for (const auto& veh : run.steps[k].vehicles) {
      if (veh.spec.kind != record::VehicleKind::kMev) continue;
      EXPECT_GE(veh.state.x - veh.spec.length_m / 2.0, v.x_min_m) << veh.spec.id << " step " << k;
      EXPECT_LE(veh.state.x + veh.spec.length_m / 2.0, v.x_max_m) << veh.spec.id << " step " << k;
    }
  }
  // The window moved: it follows (M1 travels 89 m).
  EXPECT_GT(shot.views.back().x_min_m - shot.views.front().x_min_m, 20.0);
}

TEST(CameraTest, FollowScaleGivesSixtyPixelVehiclesAndTheRoadFillsTheFrameHeight) {
  for (const int width : {640, 1280, 1920}) {
    const auto run = diverging_run();
    const Style style = frame_style(width);
    const CameraShot shot = camera_shot(run, CameraMode::kFollow, style);
    EXPECT_GE(shot.scale_px_per_m * 4.0, 60.0 * width / 1280.0) << width;
    EXPECT_EQ(shot.height_px % 2, 0);
    const double road_px = run.scenario.road.y_max_m() * shot.scale_px_per_m;
    // The road fills the plot's height (the rest is its 0.6 m margins), and at 1280 px
    // and more, most of the frame's (header, axis labels and HUD take the rest).
    const double frame_h = static_cast<double>(shot.height_px);
    const double plot_px =
        plot_area({0.0, 0.0, static_cast<double>(width), frame_h - hud_height_px(run, style)},
                  style)
            .h;
    EXPECT_GT(road_px / plot_px, 0.85) << width << "x" << shot.height_px;
    if (width >= 1280) {
      EXPECT_GT(road_px / frame_h, 0.45) << width << "x" << shot.height_px;
    }
    // The composed frame shows the window asked for at that scale.
    Style at = style;
    at.height_px = shot.height_px;
    at.view = shot.views[40];
    const Scene scene = compose(run, 40, at);
    for (const auto& item : scene.items) {
      if (const auto* box = std::get_if<Box>(&item); box && box->role == Role::kVehicle) {
        EXPECT_NEAR(box->length_px, 4.0 * shot.scale_px_per_m, 0.5);
      }
    }
  }
}

TEST(CameraTest, FitAndFixedAreOneWindowForTheWholeRun) {
  const auto run = diverging_run(20);
  const Style style = frame_style(800);
  const CameraShot fit = camera_shot(run, CameraMode::kFit, style);
  ASSERT_EQ(fit.views.size(), 20u);
  const record::View whole = fit_view(run);
  // A window much wider than 800x480's plot: the frame is only as high as it needs.
  EXPECT_EQ(fit.height_px, fitted_height_px(run, whole, style));
  EXPECT_LT(fit.height_px, 480);
  for (const auto& v : fit.views) EXPECT_EQ(v, whole);
  const record::View window{-5.0, 45.0, -1.0, 9.0};
  const CameraShot fixed = camera_shot(run, CameraMode::kFixed, style, window);
  EXPECT_EQ(fixed.height_px, 480);  // a window given keeps the frame given
  for (const auto& v : fixed.views) EXPECT_EQ(v, window);
  EXPECT_THROW(camera_shot(run, CameraMode::kFixed, style), InputError);
  EXPECT_EQ(camera_named("follow"), CameraMode::kFollow);
  EXPECT_EQ(camera_named("zoom"), std::nullopt);
}

TEST(CameraTest, ReadableMarksDrawACrossOnlyWhereDesireDiffersFromPlan) {
  auto run = testing::two_mev_run(4);
  // M1: desired = planned except its last 5 points; M2: identical.
  auto& m1 = run.steps[2].vehicles[0];
  m1.desired = m1.planned;
  for (std::size_t i = m1.desired->points.size() - 5; i < m1.desired->points.size(); ++i)
    m1.desired->points[i].y += 0.5;
  run.steps[2].vehicles[1].desired = run.steps[2].vehicles[1].planned;
  Style style = frame_style(1280);
  int crosses = 0, circles = 0;
  double cross_half = 0.0, circle_r = 0.0;
  for (const auto& item : compose(run, 2, style).items) {
    if (const auto* c = std::get_if<Cross>(&item); c && c->role == Role::kDesiredPoint) {
      ++crosses;
      cross_half = c->half_px;
    }
    if (const auto* c = std::get_if<Circle>(&item); c && c->role == Role::kPlannedPoint) {
      ++circles;
      circle_r = c->radius_px;
    }
  }
  EXPECT_EQ(crosses, 5);
  EXPECT_EQ(circles, 2 * 22);       // the first point of each lies on its own body
  EXPECT_GT(cross_half, circle_r);  // a cross over a circle shows both
  EXPECT_FALSE(plan_equals_desire(run.steps[2].vehicles[0]));
  EXPECT_TRUE(plan_equals_desire(run.steps[2].vehicles[1]));
  // Without readable marks (golden frames, figures) every desired point is a cross.
  style.readable_marks = false;
  crosses = 0;
  for (const auto& item : compose(run, 2, style).items) {
    if (const auto* c = std::get_if<Cross>(&item); c && c->role == Role::kDesiredPoint) ++crosses;
  }
  EXPECT_EQ(crosses, 2 * 22);
}

TEST(CameraTest, HudBandGivesEachMevItsSpeedAccelerationImportanceAndPlanVersusDesire) {
  auto run = testing::two_mev_run(4);
  auto& m1 = run.steps[2].vehicles[0];  // M1's desire differs from its plan (a swerve)
  m1.state.accel = -2.5;
  m1.importance = 0.75;
  run.steps[2].vehicles[1].desired = run.steps[2].vehicles[1].planned;
  Style style = frame_style(1280);
  const double band = hud_height_px(run, style);
  ASSERT_GT(band, 0.0);
  std::vector<std::string> texts;
  double top = 1e9;
  const Scene frame = compose(run, 2, style);
  for (const auto& item : frame.items) {
    if (const auto* t = std::get_if<Text>(&item); t && t->role == Role::kHud)
      texts.push_back(t->utf8);
    if (const auto* b = std::get_if<FilledRect>(&item); b && b->role == Role::kHud)
      top = std::min(top, b->rect.y);
  }
  EXPECT_EQ(texts, (std::vector<std::string>{
                       "M1  15.00 m/s  -2.50 m/s\u00b2", "K 0.75  plan \u2260 desire",
                       "M2  15.00 m/s  +0.00 m/s\u00b2", "K 0.00  plan = desire"}));
  EXPECT_DOUBLE_EQ(top, frame.height_px - band);  // the band is the frame's bottom
  style.hud = false;
  EXPECT_EQ(hud_height_px(run, style), 0.0);
  for (const auto& item : compose(run, 2, style).items) {
    if (const auto* t = std::get_if<Text>(&item)) {
      EXPECT_NE(t->role, Role::kHud);
    }
  }
}

// A follow-camera frame of Fig. 4 at step 33, 1280 px wide, shows
// every MEV at least 60 px long, measured in the drawn pixels of its body colour.
TEST(CameraTest, Fig4Step33EveryMevIsAtLeastSixtyPixelsLongAt1280) {
  const auto run =
      sim::simulate(record::load_scenario(DVP_SOURCE_DIR "/scenarios/fig4_five_mevs.toml"), {2});
  const Style style = frame_style(1280);
  const CameraShot shot = camera_shot(run, CameraMode::kFollow, style);
  Style at = style;
  at.height_px = shot.height_px;
  at.view = shot.views[33];
  const Scene scene = compose(run, 33, at);
  const image::Image image = draw_cairo(scene);
  ASSERT_EQ(image.width, 1280);
  int mevs = 0;
  for (const auto& item : scene.items) {
    const auto* box = std::get_if<Box>(&item);
    if (!box || box->role != Role::kVehicle || !box->fill) continue;
    ++mevs;
    // A row across the body, off its centre line (where the label and the first planned
    // circles are): the span of pixels of its fill colour.
    const int row = static_cast<int>(std::lround(box->centre.y + 0.3 * box->width_px));
    ASSERT_GE(row, 0);
    ASSERT_LT(row, image.height);
    int first = -1, last = -1, count = 0;
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, row);
      if (std::abs(p[0] - box->fill->r) <= 2 && std::abs(p[1] - box->fill->g) <= 2 &&
          std::abs(p[2] - box->fill->b) <= 2) {
        if (first < 0) first = x;
        last = x;
        ++count;
      }
    }
    EXPECT_GE(last - first + 1, 60) << "MEV at x px " << box->centre.x;
    EXPECT_GE(count, 50) << "MEV at x px " << box->centre.x;
    EXPECT_GE(box->length_px, 60.0);
  }
  EXPECT_EQ(mevs, 5);
}

}  // namespace
}  // namespace dvp::render
