#include "dvp/render/paper_figures.hpp"

#include <gtest/gtest.h>

#include "dvp/base/error.hpp"
#include "test_runs.hpp"

namespace dvp::render {
namespace {

using testing::two_mev_run;

TEST(PaperFigures, FiveFiguresWithThePapersCaptions) {
  const auto& f = paper_figures();
  ASSERT_EQ(f.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(f[i].number, i + 1);
    EXPECT_EQ(f[i].caption.rfind("Figure " + std::to_string(i + 1) + ".", 0), 0u);
  }
}

TEST(PaperFigures, Fig1IsSteps0To3WithLaneSpacingAndLengthInTheCaption) {
  const auto run = two_mev_run(10);
  const FigureSpec spec = paper_figure_spec(1, run);
  ASSERT_EQ(spec.panels.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(spec.panels[k].step, k);
  EXPECT_NE(spec.caption.find("lane spacing of 2.5 m and vehicle length of 4.0 m"),
            std::string::npos);
}

TEST(PaperFigures, ScenarioViewIsTheFiguresWindow) {
  auto run = two_mev_run(10);
  EXPECT_FALSE(paper_figure_spec(1, run).view.has_value());
  run.scenario.view = record::View{-5.0, 40.0, -1.0, 8.5};
  ASSERT_TRUE(paper_figure_spec(1, run).view.has_value());
  EXPECT_EQ(*paper_figure_spec(1, run).view, *run.scenario.view);
}

TEST(PaperFigures, Fig2IsStep6) {
  const auto spec = paper_figure_spec(2, two_mev_run(10));
  ASSERT_EQ(spec.panels.size(), 1u);
  EXPECT_EQ(spec.panels[0].step, 6);
  EXPECT_THROW(paper_figure_spec(2, two_mev_run(6)), InputError);
}

TEST(PaperFigures, Fig3IsTheFirstStepOfHardBraking) {
  auto run = two_mev_run(10);
  run.steps[4].vehicles[0].state.accel = -3.0;
  run.steps[6].vehicles[0].state.accel = -6.5;
  run.steps[7].vehicles[0].state.accel = -7.5;
  EXPECT_EQ(first_hard_braking_step(run), 6);
  EXPECT_EQ(paper_figure_spec(3, run).panels.at(0).step, 6);
  EXPECT_NE(paper_figure_spec(3, run).panels.at(0).header.find("a = -6.5 m/s"), std::string::npos);
  run.steps[6].vehicles[0].state.accel = -4.0;
  run.steps[7].vehicles[0].state.accel = -5.0;
  EXPECT_EQ(first_hard_braking_step(run), 7);  // never -6: the strongest braking
}

TEST(PaperFigures, Fig4EndsWhenEveryMevIsPastTheObstacle) {
  auto run = two_mev_run(40);
  for (auto& s : run.steps) {  // both MEVs pass H1 (x 22) from step 30
    for (auto& v : s.vehicles) {
      if (v.spec.kind == record::VehicleKind::kMev) v.state.x = s.step * 1.0 - 6.0;
    }
  }
  const auto spec = paper_figure_spec(4, run);
  ASSERT_EQ(spec.panels.size(), 4u);
  EXPECT_EQ(spec.panels[0].step, 0);
  EXPECT_EQ(spec.panels[3].step, 31);  // x - 2 > 22 first at step 31
  EXPECT_LT(spec.panels[1].step, spec.panels[2].step);
  // A vehicle that brakes to a halt before the obstacle also ends the manoeuvre.
  for (auto& s : run.steps) {
    if (s.step >= 12) {
      s.vehicles[0].state.x = 5.0;
      s.vehicles[0].state.speed = 0.0;
    }
  }
  EXPECT_EQ(paper_figure_spec(4, run).panels[3].step, 31);  // M2 still has to pass
  for (auto& s : run.steps) {
    if (s.step >= 15) s.vehicles[1].state.speed = 0.2;
  }
  EXPECT_EQ(paper_figure_spec(4, run).panels[3].step, 15);
}

TEST(PaperFigures, Fig5FindsTheAlternatingWindow) {
  auto run = two_mev_run(20);
  // M1's planned end point: straight until step 8, then alternating swerve / no swerve.
  for (auto& s : run.steps) {
    auto& m1 = s.vehicles[0];
    const double dy = (s.step >= 8 && s.step % 2 == 0) ? 1.5 : 0.0;
    m1.planned->points.back().y = m1.state.y + dy;
  }
  const auto spec = paper_figure_spec(5, run);
  ASSERT_EQ(spec.panels.size(), 4u);
  EXPECT_EQ(spec.panels[0].step, 7);  // 7->8 up, 8->9 down, 9->10 up: two flips
  for (int k = 1; k < 4; ++k) EXPECT_EQ(spec.panels[k].step, spec.panels[0].step + k);
}

}  // namespace
}  // namespace dvp::render
