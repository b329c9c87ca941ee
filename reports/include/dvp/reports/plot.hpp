#pragma once
// Line plots of a run over time for the report pages, composed as a render::Scene (so
// they are drawn by the project's own Cairo backend, text in the project font) and
// written as SVG.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dvp/record/record.hpp"
#include "dvp/render/scene.hpp"

namespace dvp::reports {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;  // non-finite values break the line
  render::Rgba colour;
  bool dashed = false;
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
  int width_px = 560;
  int height_px = 260;
  // Fixed y range; otherwise fitted to the finite data (with a little margin).
  std::optional<double> y_min;
  std::optional<double> y_max;
  // Named x positions (a sweep's variants): category k sits at x = k + 1, labelled with
  // its name, and the axis runs from 0.5 to n + 0.5; empty: a numeric x axis.
  std::vector<std::string> x_categories;
};

// Where a plot's data window sits in its image, so a page can draw over it (the
// use-case page's cursor at the scrubbed step): pixels of the image_width_px x
// image_height_px picture, and the x range the window's width spans.
struct PlotWindow {
  int image_width_px = 0;
  int image_height_px = 0;
  double left_px = 0.0;
  double top_px = 0.0;
  double width_px = 0.0;
  double height_px = 0.0;
  double x0 = 0.0;
  double x1 = 1.0;
};

// The window compose_plot draws `spec`'s data in.
PlotWindow plot_window(const PlotSpec& spec);

// "Nice" tick values (1, 2, 2.5 or 5 times a power of ten) covering [lo, hi], about
// `target` of them. lo == hi gives a small range around the value.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

// Axes, ticks and labels as Role::kAxis, one Polyline (Role::kDecoration) per
// contiguous finite run of each series, a legend (Role::kLegend) and the title. A series
// that draws exactly over an earlier one (same points) is named in the legend as
// "M2 (= M1)", since its line is hidden.
// Throws InputError if a series' x and y differ in length.
render::Scene compose_plot(const PlotSpec& spec);

// compose_plot drawn by the Cairo backend as SVG text.
std::string plot_svg(const PlotSpec& spec);

// plot_svg for a page that holds several plots inline: no XML declaration, and every id
// (Cairo names glyphs and clips glyph0-0, clip1, ... in each file) and every reference
// to one starts with `id_prefix`, so one plot never draws with another's glyphs.
std::string plot_svg_inline(const PlotSpec& spec, std::string_view id_prefix);

// The highest value the TTC and THW plots show (s).
inline constexpr double kCriticalityPlotMaxS = 10.0;

// The report's plots of one run, each with a file stem: speed, y, acceleration,
// minimum separation, TTC (with the threshold of criticality.hpp) and THW to the vehicle
// ahead, planned vs desired cost and importance K, per MEV over time.
struct NamedPlot {
  std::string stem;  // "speed", "y", "accel", "separation", "ttc", "thw", "cost", "importance"
  PlotSpec spec;
};
std::vector<NamedPlot> run_plots(const record::RunRecord& run);

}  // namespace dvp::reports
