// SVG line plots: ticks, the Scene's primitives and the SVG text.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "dvp/base/error.hpp"
#include "dvp/reports/plot.hpp"

using namespace dvp;
using namespace dvp::reports;

namespace {

int count_series_polylines(const render::Scene& scene) {
  int n = 0;
  bool clipped = false;
  for (const auto& item : scene.items) {
    if (const auto* c = std::get_if<render::Clip>(&item)) clipped = c->rect.has_value();
    if (std::holds_alternative<render::Polyline>(item)) n += clipped ? 1 : 0;
  }
  return n;
}

}  // namespace

TEST(Plot, NiceTicksCoverTheRangeWithRoundSteps) {
  const auto t = nice_ticks(0.0, 6.0, 6);
  ASSERT_GE(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_GE(t.back(), 6.0);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 1.0);
  const auto u = nice_ticks(-0.13, 0.92, 5);
  EXPECT_LE(u.front(), -0.13);
  EXPECT_GE(u.back(), 0.92);
  EXPECT_NEAR(u[1] - u[0], 0.25, 1e-12);
  const auto flat = nice_ticks(15.0, 15.0, 5);
  EXPECT_LT(flat.front(), 15.0);
  EXPECT_GT(flat.back(), 15.0);
  EXPECT_TRUE(nice_ticks(0.0, std::numeric_limits<double>::infinity(), 5).empty());
}

TEST(Plot, NonFiniteValuesBreakTheLine) {
  PlotSpec spec;
  spec.title = "t";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  spec.series.push_back({"a", {0, 1, 2, 3, 4}, {1, 2, nan, 3, 4}, {0, 0, 0, 255}, false});
  spec.series.push_back({"b", {0, 1}, {0, 1}, {255, 0, 0, 255}, true});
  const render::Scene scene = compose_plot(spec);
  EXPECT_EQ(scene.width_px, spec.width_px);
  EXPECT_EQ(count_series_polylines(scene), 3);  // a: two pieces, b: one
  // Legend: one sample line and one label per series.
  int legend_text = 0;
  for (const auto& item : scene.items) {
    if (const auto* t = std::get_if<render::Text>(&item))
      legend_text += t->role == render::Role::kLegend ? 1 : 0;
  }
  EXPECT_EQ(legend_text, 2);
}

TEST(Plot, MismatchedSeriesIsInputError) {
  PlotSpec spec;
  spec.series.push_back({"a", {0, 1}, {1}, {}, false});
  EXPECT_THROW(compose_plot(spec), InputError);
}

TEST(Plot, SvgOutputIsAnSvgDocument) {
  PlotSpec spec;
  spec.title = "Speed";
  spec.series.push_back({"M1", {0, 1, 2}, {15, 14, 12}, {0, 114, 178, 255}, false});
  const std::string svg = plot_svg(spec);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(svg.find("http-equiv"), std::string::npos);
  EXPECT_EQ(plot_svg(spec), svg);  // deterministic
}

// A sweep's variants are names, not numbers: one tick per variant, labelled with it.
TEST(Plot, CategoriesLabelTheXTicks) {
  PlotSpec spec;
  spec.title = "rate";
  spec.x_categories = {"paper", "noncoop"};
  spec.series.push_back({"paper", {1, 1}, {0.1, 0.2}, {0, 0, 0, 255}, false});
  spec.series.push_back({"noncoop", {2, 2}, {0.3, 0.4}, {255, 0, 0, 255}, false});
  std::vector<std::string> axis;
  for (const auto& item : compose_plot(spec).items) {
    const auto* t = std::get_if<render::Text>(&item);
    if (t && t->role == render::Role::kAxis) axis.push_back(t->utf8);
  }
  EXPECT_NE(std::find(axis.begin(), axis.end(), "paper"), axis.end());
  EXPECT_NE(std::find(axis.begin(), axis.end(), "noncoop"), axis.end());
  EXPECT_EQ(std::find(axis.begin(), axis.end(), "1.5"), axis.end());  // no numeric x tick
}

TEST(Plot, RunPlotsHaveOneSeriesPerMev) {
  record::RunRecord run;
  for (int k = 0; k < 3; ++k) {
    record::StepRecord s;
    s.step = k;
    s.t_s = 0.04 * k;
    for (const char* id : {"M1", "M2", "H1"}) {
      record::VehicleRecord v;
      v.spec.id = id;
      v.spec.kind = id[0] == 'H' ? record::VehicleKind::kHdv : record::VehicleKind::kMev;
      v.state.x = id[0] == 'H' ? 30.0 : 1.0 * k;
      v.state.y = id[1] == '2' ? 3.75 : 1.25;
      v.state.speed = 15.0 - k;
      if (v.spec.kind == record::VehicleKind::kMev) {
        v.planned = record::TrajectoryRecord{{}, 10.0 + k};
        v.desired = record::TrajectoryRecord{{}, 5.0 + k};
        v.importance = 0.5;
      }
      s.vehicles.push_back(v);
    }
    run.steps.push_back(s);
  }
  const auto plots = run_plots(run);
  ASSERT_EQ(plots.size(), 8u);
  std::vector<std::string> stems;
  for (const auto& p : plots) stems.push_back(p.stem);
  EXPECT_EQ(stems, (std::vector<std::string>{"speed", "y", "accel", "separation", "ttc", "thw",
                                             "cost", "importance"}));
  EXPECT_EQ(plots[0].spec.series.size(), 2u);
  EXPECT_EQ(plots[0].spec.series[1].label, "M2");
  EXPECT_DOUBLE_EQ(plots[0].spec.series[0].y[2], 13.0);
  EXPECT_EQ(plots[3].spec.series.size(), 1u);
  ASSERT_EQ(plots[6].spec.series.size(), 4u);  // planned and desired per MEV
  EXPECT_FALSE(plots[6].spec.series[0].dashed);
  EXPECT_TRUE(plots[6].spec.series[1].dashed);
  // Cost on log10(1 + cost), so a collision's spike leaves the other steps readable.
  EXPECT_DOUBLE_EQ(plots[6].spec.series[1].y[1], std::log10(7.0));
  EXPECT_EQ(plots[6].spec.y_label, "log10(1 + cost)");
}

// Two MEVs at the same speed draw one line; the legend says the second is under the first.
TEST(Plot, ASeriesHiddenUnderAnEarlierOneSaysSoInTheLegend) {
  PlotSpec spec;
  spec.title = "speed";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  spec.series.push_back({"M1", {0, 1, 2}, {5, nan, 7}, {0, 0, 255, 255}, false});
  spec.series.push_back({"M2", {0, 1, 2}, {5, nan, 7}, {255, 0, 0, 255}, false});
  spec.series.push_back({"M3", {0, 1, 2}, {5, 6, 7}, {0, 255, 0, 255}, false});
  std::vector<std::string> legend;
  for (const auto& item : compose_plot(spec).items) {
    const auto* t = std::get_if<render::Text>(&item);
    if (t && t->role == render::Role::kLegend) legend.push_back(t->utf8);
  }
  EXPECT_EQ(legend, (std::vector<std::string>{"M1", "M2 (= M1)", "M3"}));
}
