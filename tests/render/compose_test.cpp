#include "dvp/render/compose.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dvp/base/error.hpp"
#include "scene_items.hpp"
#include "test_runs.hpp"

namespace dvp::render {
namespace {

using testing::of;
using testing::two_mev_run;

bool inside(const RectPx& r, Vec2 p) {
  return p.x >= r.x && p.x <= r.x + r.w && p.y >= r.y && p.y <= r.y + r.h;
}

TEST(Compose, OneCirclePerPlannedPointOneCrossPerDesiredPointOneBoxPerVehicle) {
  const auto run = two_mev_run(4, 23);
  const Scene s = compose(run, 2);
  EXPECT_EQ(s.width_px, 1600);
  // The fitted window is wider than 1600x600's plot: the frame is as high as it needs.
  EXPECT_EQ(s.height_px, fitted_height_px(run, fit_view(run), Style{}));
  EXPECT_LT(s.height_px, 600);
  // Every point but the first, which lies on the vehicle's own body.
  EXPECT_EQ(of<Circle>(s, Role::kPlannedPoint).size(), 44u);
  EXPECT_EQ(of<Cross>(s, Role::kDesiredPoint).size(), 44u);
  EXPECT_EQ(of<Box>(s, Role::kVehicle).size(), 2u);
  EXPECT_EQ(of<Box>(s, Role::kObstacle).size(), 1u);  // H1 never moves
  EXPECT_EQ(of<Box>(s, Role::kCollisionMark).size(), 0u);
  const auto labels = of<Text>(s, Role::kVehicleLabel);
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_EQ(labels[0].utf8, "M1");
  EXPECT_EQ(labels[1].utf8, "M2");
  EXPECT_EQ(labels[2].utf8, "H1");
  // Road: 3 lanes -> 2 dashed markings, 2 solid edges.
  const auto markings = of<Polyline>(s, Role::kLaneMarking);
  ASSERT_EQ(markings.size(), 2u);
  for (const auto& m : markings) EXPECT_FALSE(m.stroke.dash_px.empty());
  const auto edges = of<Polyline>(s, Role::kRoadEdge);
  ASSERT_EQ(edges.size(), 2u);
  for (const auto& e : edges) EXPECT_TRUE(e.stroke.dash_px.empty());
  // Legend symbols are not counted as trajectory points.
  EXPECT_EQ(of<Circle>(s, Role::kLegend).size(), 1u);
  EXPECT_EQ(of<Cross>(s, Role::kLegend).size(), 1u);
}

TEST(Compose, PointsAreInTheirVehiclesColours) {
  const auto run = two_mev_run();
  const Scene s = compose(run, 1);
  const auto circles = of<Circle>(s, Role::kPlannedPoint);
  ASSERT_EQ(circles.size(), 44u);
  EXPECT_EQ(circles.front().stroke->color, mev_colour(0));
  EXPECT_EQ(circles.back().stroke->color, mev_colour(1));
  EXPECT_NE(mev_colour(0), mev_colour(1));
}

// A broadcast the V2V link lost is drawn faded, by how many receivers lost it;
// one nobody lost keeps its colour exactly.
TEST(Compose, LostBroadcastIsFaded) {
  auto run = two_mev_run();
  run.steps[2].vehicles[1].lost_by = {"M1"};  // M2's broadcast, lost by its one receiver
  const Scene s = compose(run, 2);
  const auto circles = of<Circle>(s, Role::kPlannedPoint);
  ASSERT_EQ(circles.size(), 44u);
  EXPECT_EQ(circles.front().stroke->color, mev_colour(0));
  EXPECT_EQ(circles.back().stroke->color.a, std::lround(mev_colour(1).a * 0.25));
}

TEST(Compose, CollidedVehicleIsMarked) {
  auto run = two_mev_run();
  run.steps[2].vehicles[1].collided = true;  // M2
  const Scene s = compose(run, 2);
  const auto marks = of<Box>(s, Role::kCollisionMark);
  ASSERT_EQ(marks.size(), 1u);
  const auto bodies = of<Box>(s, Role::kVehicle);
  const Box& m2 = bodies[1];
  EXPECT_EQ(marks[0].centre, m2.centre);
  EXPECT_GT(marks[0].length_px, m2.length_px);
  EXPECT_GT(marks[0].width_px, m2.width_px);
  ASSERT_TRUE(marks[0].stroke.has_value());
  EXPECT_FALSE(marks[0].stroke->dash_px.empty());
  const auto words = of<Text>(s, Role::kCollisionMark);
  ASSERT_EQ(words.size(), 1u);
  EXPECT_EQ(words[0].utf8, "collided");
  EXPECT_EQ(of<Box>(compose(run, 1), Role::kCollisionMark).size(), 0u);
}

TEST(Compose, NonCooperativeMevIsDashedAndLabelledNc) {
  auto run = two_mev_run(4, 23);
  for (auto& st : run.steps) st.vehicles[1].spec.mode = record::Mode::kNonCooperative;  // M2
  const Scene s = compose(run, 2);
  const auto labels = of<Text>(s, Role::kVehicleLabel);
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_EQ(labels[0].utf8, "M1");
  EXPECT_EQ(labels[1].utf8, "M2 nc");
  const auto boxes = of<Box>(s, Role::kVehicle);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_TRUE(boxes[0].stroke->dash_px.empty());
  EXPECT_FALSE(boxes[1].stroke->dash_px.empty());
}

TEST(Compose, MovingHdvIsAVehicleNotAnObstacle) {
  auto run = two_mev_run();
  for (auto& st : run.steps) st.vehicles[2].state.speed = 5.0;
  const Scene s = compose(run, 0);
  EXPECT_EQ(of<Box>(s, Role::kObstacle).size(), 0u);
  EXPECT_EQ(of<Box>(s, Role::kVehicle).size(), 3u);
  Style style;
  style.show_hdv_predictions = true;
  // Drawn from the record's forecast (what the planners used), none where it has none.
  EXPECT_EQ(of<Circle>(compose(run, 0, style), Role::kHdvPrediction).size(), 0u);
  run.steps[1].vehicles[2].forecast =  // ahead of its body (20 to 24 m)
      std::vector<record::Point>{{25, 1.25}, {26, 1.25}, {27, 1.25}};
  const auto marks = of<Circle>(compose(run, 1, style), Role::kHdvPrediction);
  ASSERT_EQ(marks.size(), 3u);
  EXPECT_LT(marks[0].centre.x, marks[2].centre.x);
}

TEST(Compose, FittedViewHoldsEveryVehicleAndPointAtEqualScale) {
  const auto run = two_mev_run();
  const record::View v = fit_view(run);
  EXPECT_LE(v.x_min_m, -2.0);  // M1's rear at step 0
  EXPECT_GE(v.x_max_m, 24.0);  // the obstacle's front; last points at 1.8 + 24.15
  EXPECT_GE(v.x_max_m, 1.8 + 1.05 * 23);
  EXPECT_LE(v.y_min_m, 0.0);
  EXPECT_GE(v.y_max_m, 7.5);
  for (int step = 0; step < 4; ++step) {
    const Scene s = compose(run, step);
    const RectPx plot = plot_area({0, 0, 1600, 600}, Style{});
    for (const auto& c : of<Circle>(s, Role::kPlannedPoint)) EXPECT_TRUE(inside(plot, c.centre));
    for (const auto& c : of<Cross>(s, Role::kDesiredPoint)) EXPECT_TRUE(inside(plot, c.centre));
    for (const auto& b : of<Box>(s, Role::kVehicle)) {
      EXPECT_TRUE(inside(plot, b.centre));
      EXPECT_NEAR(b.length_px / b.width_px, 4.0 / 1.8, 1e-9);  // equal scale on both axes
    }
  }
}

TEST(Compose, ViewIsTheSameForEveryStepSoVideosDoNotJitter) {
  const auto run = two_mev_run();
  const auto edge0 = of<Polyline>(compose(run, 0), Role::kRoadEdge);
  const auto edge3 = of<Polyline>(compose(run, 3), Role::kRoadEdge);
  EXPECT_EQ(edge0[0].points, edge3[0].points);
}

TEST(Compose, YIsUpAndXIsRight) {
  const auto run = two_mev_run();
  const Scene s = compose(run, 0);
  const auto bodies = of<Box>(s, Role::kVehicle);
  const auto obstacle = of<Box>(s, Role::kObstacle);
  EXPECT_LT(bodies[1].centre.y, bodies[0].centre.y);    // M2 (y = 3.75) above M1 (1.25)
  EXPECT_GT(obstacle[0].centre.x, bodies[0].centre.x);  // H1 ahead, to the right
}

TEST(Compose, HeadingTurnsTheBox) {
  auto run = two_mev_run();
  run.steps[0].vehicles[0].state.heading = 0.2;
  const auto bodies = of<Box>(compose(run, 0), Role::kVehicle);
  EXPECT_DOUBLE_EQ(bodies[0].angle_rad, -0.2);  // y flips from world to pixels
}

TEST(Compose, ScenarioViewAndStyleViewOverrideTheFit) {
  auto run = two_mev_run();
  run.scenario.view = record::View{10.0, 30.0, -5.0, 12.5};
  const RectPx plot = plot_area({0, 0, 1600, 600}, Style{});
  const record::View scen = ViewTransform::fit(resolve_view(run, Style{}), plot).visible();
  EXPECT_NEAR((scen.x_min_m + scen.x_max_m) / 2.0, 20.0, 1e-9);
  Style style;
  style.view = record::View{-10.0, 90.0, 0.0, 7.5};
  const record::View cli = ViewTransform::fit(resolve_view(run, style), plot).visible();
  EXPECT_NEAR(cli.x_min_m, -10.0, 1e-9);  // 100 m wide: x limits the scale
  EXPECT_NEAR(cli.x_max_m, 90.0, 1e-9);
}

TEST(Compose, StepOutOfRangeIsAnInputError) {
  const auto run = two_mev_run(4);
  EXPECT_THROW(compose(run, 4), InputError);
  EXPECT_THROW(compose(run, -1), InputError);
}

TEST(Compose, StepLabelNamesStepAndTime) {
  const auto labels = of<Text>(compose(two_mev_run(), 3), Role::kStepLabel);
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_NE(labels[0].utf8.find("step 3"), std::string::npos);
  EXPECT_NE(labels[0].utf8.find("t = 0.12 s"), std::string::npos);
}

TEST(ComposeFigure, StacksPanelsAtOneScaleWithCaptionBelow) {
  const auto run = two_mev_run();
  FigureSpec fig;
  for (int k = 0; k < 4; ++k) fig.panels.push_back({&run, k, "Step " + std::to_string(k)});
  fig.caption =
      "Figure 1. Desired and planned trajectories resulting in cooperation; circles are planned "
      "trajectory points, crosses are desired trajectory.";
  fig.width_px = 1000;
  const Scene s = compose_figure(fig);
  EXPECT_EQ(s.width_px, 1000);
  EXPECT_EQ(of<Circle>(s, Role::kPlannedPoint).size(), 4u * 44u);
  const auto headers = of<Text>(s, Role::kStepLabel);
  ASSERT_EQ(headers.size(), 4u);
  for (std::size_t i = 1; i < headers.size(); ++i)
    EXPECT_GT(headers[i].anchor.y, headers[i - 1].anchor.y);
  const auto caption = of<Text>(s, Role::kCaption);
  ASSERT_GE(caption.size(), 1u);
  EXPECT_EQ(caption[0].utf8.rfind("Figure 1.", 0), 0u);
  for (const auto& line : caption) {
    EXPECT_GT(line.anchor.y, headers.back().anchor.y);
    EXPECT_LE(line.anchor.x + text_width_px(line.utf8, line.size_px), 1000.0);
    EXPECT_LT(line.anchor.y, s.height_px);
  }
  EXPECT_EQ(of<Circle>(s, Role::kLegend).size(), 1u);  // one key for all panels
  // Same scale in every panel: M1's body has the same size.
  const auto bodies = of<Box>(s, Role::kVehicle);
  ASSERT_EQ(bodies.size(), 8u);
  EXPECT_DOUBLE_EQ(bodies[0].length_px, bodies[6].length_px);
}

TEST(WrapText, BreaksAtSpacesWithinWidth) {
  const auto lines = wrap_text("aaa bbb ccc ddd", 14.0, text_width_px("aaa bbb", 14.0) + 0.5);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "aaa bbb");
  EXPECT_EQ(lines[1], "ccc ddd");
}

}  // namespace
}  // namespace dvp::render
