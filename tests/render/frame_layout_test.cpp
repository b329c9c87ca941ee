// The layout of a figure-style frame as a reader needs it: marks outside the vehicle they
// belong to and spaced apart, labels on top on a halo, axis units clear of the tick
// numbers, and a long run's road filling the plot's height. Checked on compose()'s
// display list, not on pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dvp/render/camera.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/frame.hpp"
#include "scene_items.hpp"
#include "test_runs.hpp"

namespace dvp::render {
namespace {

using testing::of;
using testing::two_mev_run;

// Whether `p` lies inside the rotated rectangle `b` (pixels).
bool in_box(const Box& b, Vec2 p) {
  const double dx = p.x - b.centre.x, dy = p.y - b.centre.y;
  const double c = std::cos(b.angle_rad), s = std::sin(b.angle_rad);
  return std::abs(dx * c + dy * s) <= b.length_px / 2.0 &&
         std::abs(-dx * s + dy * c) <= b.width_px / 2.0;
}

bool meet(const RectPx& a, const RectPx& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

// The marks of the MEV drawn in `colour` (planned circles or desired crosses), in order.
std::vector<Vec2> marks_of(const Scene& s, Rgba colour, Role role) {
  std::vector<Vec2> out;
  for (const auto& item : s.items) {
    if (const auto* c = std::get_if<Circle>(&item);
        c != nullptr && c->role == role && c->stroke && c->stroke->color == colour)
      out.push_back(c->centre);
    if (const auto* x = std::get_if<Cross>(&item);
        x != nullptr && x->role == role && x->stroke.color == colour)
      out.push_back(x->centre);
  }
  return out;
}

TEST(FrameLayout, NoMarkLiesInsideItsOwnVehicle) {
  const auto run = two_mev_run(4, 23);  // point 1 is 1.05 m ahead of the centre: on the body
  for (const bool readable : {false, true}) {
    Style style;
    style.readable_marks = readable;
    const Scene s = compose(run, 2, style);
    const auto bodies = of<Box>(s, Role::kVehicle);
    ASSERT_EQ(bodies.size(), 2u);
    for (int m = 0; m < 2; ++m) {
      for (const Role role : {Role::kPlannedPoint, Role::kDesiredPoint}) {
        const auto marks = marks_of(s, mev_colour(m), role);
        if (role == Role::kPlannedPoint) {
          EXPECT_GE(marks.size(), 20u);
        }
        for (const auto& p : marks) EXPECT_FALSE(in_box(bodies[m], p)) << "M" << m + 1;
      }
    }
  }
}

TEST(FrameLayout, MarksOfAStoppedVehicleAreFewAndApart) {
  auto run = two_mev_run(4, 23);
  auto& m1 = run.steps[2].vehicles[0];
  m1.state.speed = 0.0;
  // All 23 points on the body: nothing is drawn.
  m1.planned = testing::straight(m1.state.x, m1.state.y, 0.0, 23, 0.01);
  // M2 creeping: 23 points within 25 cm just ahead of its body.
  auto& m2 = run.steps[2].vehicles[1];
  m2.state.speed = 0.3;
  m2.planned = testing::straight(m2.state.x + 2.2, m2.state.y, 0.0, 23, 0.011);
  m2.desired = m2.planned;
  const Scene s = compose(run, 2);
  EXPECT_EQ(marks_of(s, mev_colour(0), Role::kPlannedPoint).size(), 0u);
  const auto circles = marks_of(s, mev_colour(1), Role::kPlannedPoint);
  const auto crosses = marks_of(s, mev_colour(1), Role::kDesiredPoint);
  EXPECT_GE(circles.size(), 1u);
  EXPECT_LE(circles.size(), 2u);
  EXPECT_LE(crosses.size(), 2u);
  // The moving vehicles' marks keep their path, each at least a diameter from the last.
  const auto planned = of<Circle>(compose(two_mev_run(), 2), Role::kPlannedPoint);
  for (std::size_t i = 1; i < planned.size(); ++i) {
    if (!(planned[i].stroke->color == planned[i - 1].stroke->color)) continue;
    EXPECT_GE(std::hypot(planned[i].centre.x - planned[i - 1].centre.x,
                         planned[i].centre.y - planned[i - 1].centre.y),
              2.0 * planned[i].radius_px - 1e-9);
  }
}

TEST(FrameLayout, LabelsAreDrawnLastOnAHalo) {
  auto run = two_mev_run(4, 23);
  run.steps[1].vehicles[0].collided = true;
  const Scene s = compose(run, 1);
  std::size_t last_mark = 0, first_label = s.items.size();
  std::vector<std::size_t> label_at;
  for (std::size_t i = 0; i < s.items.size(); ++i) {
    const auto& item = s.items[i];
    const auto* c = std::get_if<Circle>(&item);
    const auto* x = std::get_if<Cross>(&item);
    if ((c && (c->role == Role::kPlannedPoint || c->role == Role::kHdvPrediction)) ||
        (x && x->role == Role::kDesiredPoint))
      last_mark = i;
    if (const auto* t = std::get_if<Text>(&item);
        t && (t->role == Role::kVehicleLabel || t->role == Role::kCollisionMark)) {
      first_label = std::min(first_label, i);
      label_at.push_back(i);
    }
  }
  ASSERT_EQ(label_at.size(), 4u);  // M1, M2, H1 and "collided"
  EXPECT_GT(first_label, last_mark);
  // Each label lies on a halo box drawn after every mark and before every label.
  const auto halos = of<Box>(s, Role::kVehicleLabel);
  ASSERT_EQ(halos.size(), label_at.size());
  for (const std::size_t i : label_at) {
    const Text& t = std::get<Text>(s.items[i]);
    const RectPx r = text_box_px(t);
    const bool covered = std::any_of(halos.begin(), halos.end(), [&](const Box& h) {
      return h.fill && h.fill->a >= 200 && in_box(h, {r.x + 0.5, r.y + 0.5}) &&
             in_box(h, {r.x + r.w - 0.5, r.y + r.h - 0.5});
    });
    EXPECT_TRUE(covered) << t.utf8;
  }
  std::size_t last_halo = 0;
  for (std::size_t i = 0; i < s.items.size(); ++i) {
    if (const auto* b = std::get_if<Box>(&s.items[i]); b && b->role == Role::kVehicleLabel) {
      EXPECT_GT(i, last_mark);
      last_halo = i;
    }
  }
  EXPECT_LT(last_halo, first_label);
}

TEST(FrameLayout, AxisUnitsDoNotTouchTickLabels) {
  const auto run = two_mev_run();
  // Windows whose first tick is at the plot's left edge ("-10", "-100"), and a thumbnail.
  std::vector<Style> styles(4);
  styles[0].view = record::View{-10.0, 60.0, -2.0, 9.0};
  styles[1].view = record::View{-100.0, 400.0, -40.0, 40.0};
  styles[2].font_px = 9.0;
  styles[2].width_px = 400;
  styles[2].height_px = 150;
  styles[2].view = record::View{-10.0, 60.0, -2.0, 9.0};
  for (const auto& style : styles) {
    const Scene s = compose(run, 0, style);
    std::vector<RectPx> units, ticks;
    for (const auto& t : of<Text>(s, Role::kAxis)) {
      (t.utf8 == "x [m]" || t.utf8 == "y [m]" ? units : ticks).push_back(text_box_px(t));
    }
    ASSERT_EQ(units.size(), 2u);
    EXPECT_GE(ticks.size(), 4u);
    for (const auto& u : units) {
      for (const auto& k : ticks) EXPECT_FALSE(meet(u, k));
    }
  }
}

// The header keeps clear of the legend: a title too long for the room loses the title
// (the step and time stay), one that fits keeps it.
TEST(FrameLayout, TheHeaderKeepsClearOfTheLegend) {
  auto run = two_mev_run();
  for (const bool long_title : {false, true}) {
    run.scenario.title = long_title ? "Unwanted oscillatory behaviour emerging in symmetric "
                                      "situation, drawn on a narrow frame"
                                    : "Two MEVs";
    Style style;
    style.width_px = 800;
    style.height_px = 300;
    const Scene s = compose(run, 1, style);
    const auto header = of<Text>(s, Role::kStepLabel);
    ASSERT_EQ(header.size(), 1u);
    EXPECT_EQ(header[0].utf8.find(run.scenario.title) != std::string::npos, !long_title);
    EXPECT_NE(header[0].utf8.find("step 1"), std::string::npos);
    const auto legend = of<Text>(s, Role::kLegend);
    ASSERT_EQ(legend.size(), 2u);
    for (const auto& l : legend) EXPECT_FALSE(meet(text_box_px(header[0]), text_box_px(l)));
  }
}

// A run 200 m long on a 7.5 m road.
record::RunRecord wide_run() {
  auto run = two_mev_run(4, 23);
  for (auto& s : run.steps) {
    s.vehicles[0].state.x += 50.0 * s.step;
    s.vehicles[0].planned = testing::straight(s.vehicles[0].state.x, 1.25, 0.0, 23);
    s.vehicles[2].state.x = 180.0;
  }
  return run;
}

TEST(FrameLayout, AWideRunsRoadFillsThePlotHeight) {
  const auto run = wide_run();
  const record::View fit = fit_view(run);
  const Scene s = compose(run, 3);
  EXPECT_EQ(s.width_px, 1600);
  EXPECT_LT(s.height_px, 600);
  EXPECT_EQ(s.height_px % 2, 0);
  const RectPx plot = plot_area({0, 0, 1600, static_cast<double>(s.height_px)}, Style{});
  const auto road = of<FilledRect>(s, Role::kRoadSurface);
  ASSERT_EQ(road.size(), 1u);
  EXPECT_GE(road[0].rect.h, 0.8 * plot.h);  // 7.5 m of the 8.7 m shown
  // The whole run's x extent stays visible.
  const record::View shown = ViewTransform::fit(fit, plot).visible();
  EXPECT_LE(shown.x_min_m, fit.x_min_m + 1e-9);
  EXPECT_GE(shown.x_max_m, fit.x_max_m - 1e-9);
  // The same frame through with_fixed_view (videos, thumbnails) and the fit camera.
  const FrameOptions fixed = with_fixed_view(run, FrameOptions{});
  EXPECT_EQ(fixed.height_px, s.height_px);
  const CameraShot shot = camera_shot(run, CameraMode::kFit, FrameOptions{});
  EXPECT_EQ(shot.height_px, s.height_px);
  // The report's thumbnail (400 px wide, from a 1280x480 frame): as low as the road.
  FrameOptions report_frame;
  report_frame.width_px = 1280;
  report_frame.height_px = 480;
  const image::Image thumb = render_thumbnail(run, 3, with_fixed_view(run, report_frame), 400);
  EXPECT_EQ(thumb.width, 400);
  EXPECT_LT(thumb.height, 400 * 480 / 1280 / 2);
  // A window given, on the command line or in the scenario, keeps the size given.
  Style given;
  given.view = fit;
  EXPECT_EQ(compose(run, 3, given).height_px, 600);
  auto with_view = run;
  with_view.scenario.view = fit;
  EXPECT_EQ(compose(with_view, 3).height_px, 600);
  EXPECT_EQ(camera_shot(run, CameraMode::kFixed, FrameOptions{}, fit).height_px, 600);
  // A short run keeps the height it is given and widens x instead.
  Style narrow;
  narrow.view = record::View{0.0, 10.0, 0.0, 7.5};
  EXPECT_EQ(compose(run, 3, narrow).height_px, 600);
}

}  // namespace
}  // namespace dvp::render
