// Line plots as a render::Scene, written as SVG by the Cairo backend.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "dvp/base/error.hpp"
#include "dvp/render/cairo_backend.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/ticks.hpp"
#include "dvp/reports/criticality.hpp"
#include "dvp/reports/metrics.hpp"
#include "dvp/reports/plot.hpp"

namespace dvp::reports {
namespace {

using render::HAlign;
using render::Polyline;
using render::Rgba;
using render::Role;
using render::Stroke;
using render::Text;
using render::VAlign;
using render::Vec2;

constexpr double kLeft = 64.0;
constexpr double kRight = 124.0;  // legend column
constexpr double kTop = 30.0;
constexpr double kBottom = 44.0;
constexpr double kFont = 11.0;
const Rgba kInk{40, 40, 40, 255};
const Rgba kGrid{225, 225, 225, 255};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-12) {
    const double pad = std::max(1.0, std::abs(lo) * 0.1);
    lo -= pad;
    hi += pad;
  }
  target = std::max(2, target);
  const double step = render::nice_step((hi - lo) / target);
  std::vector<double> ticks;
  const double first = std::floor(lo / step + 1e-9) * step;
  for (int i = 0; i < 1000; ++i) {
    const double v = first + i * step;
    ticks.push_back(v);
    if (v >= hi - 1e-9 * step) break;
  }
  return ticks;
}

namespace {

// Whether two series draw the same line: the same x and, where either is finite, the
// same y (to a millionth of the larger magnitude).
bool same_line(const Series& a, const Series& b) {
  if (a.x != b.x || a.y.size() != b.y.size()) return false;
  bool any = false;
  for (std::size_t i = 0; i < a.y.size(); ++i) {
    const bool fa = std::isfinite(a.y[i]), fb = std::isfinite(b.y[i]);
    if (fa != fb) return false;
    if (!fa) continue;
    any = true;
    if (std::abs(a.y[i] - b.y[i]) > 1e-6 * std::max({1.0, std::abs(a.y[i]), std::abs(b.y[i])}))
      return false;
  }
  return any;
}

// Legend labels: a series drawn exactly over an earlier one is hidden by it, so its label
// says which ("M2 (= M1)").
std::vector<std::string> legend_labels(const PlotSpec& spec) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    std::string label = spec.series[i].label;
    for (std::size_t j = 0; j < i; ++j) {
      if (same_line(spec.series[i], spec.series[j])) {
        label += " (= " + spec.series[j].label + ")";
        break;
      }
    }
    out.push_back(std::move(label));
  }
  return out;
}

// The data window and its pixel rectangle.
struct Frame {
  render::RectPx plot;
  double x0, x1, y0, y1;
  std::vector<double> xt, yt;  // ticks
  Vec2 to_px(double x, double y) const {
    return Vec2{plot.x + (x - x0) / (x1 - x0) * plot.w,
                plot.y + plot.h - (y - y0) / (y1 - y0) * plot.h};
  }
};

// Fitted to every finite point (the spec's y limits win), on nice ticks.
Frame frame_for(const PlotSpec& spec) {
  Range xr, yr;
  for (const auto& s : spec.series) {
    if (s.x.size() != s.y.size()) {
      throw InputError(fmt::format("plot '{}'", spec.title),
                       fmt::format("series '{}' has {} x values but {} y values", s.label,
                                   s.x.size(), s.y.size()));
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xr.add(s.x[i]);
        yr.add(s.y[i]);
      }
    }
  }
  if (xr.empty()) xr = {0.0, 1.0};
  if (yr.empty()) yr = {0.0, 1.0};
  if (spec.y_min) yr.lo = *spec.y_min;
  if (spec.y_max) yr.hi = *spec.y_max;
  Frame f;
  f.yt = nice_ticks(yr.lo, yr.hi, 5);
  if (spec.x_categories.empty()) {
    f.xt = nice_ticks(xr.lo, xr.hi, 6);
    f.x0 = f.xt.front();
    f.x1 = f.xt.back();
  } else {
    for (std::size_t k = 0; k < spec.x_categories.size(); ++k)
      f.xt.push_back(static_cast<double>(k + 1));
    f.x0 = 0.5;
    f.x1 = static_cast<double>(spec.x_categories.size()) + 0.5;
  }
  f.y0 = spec.y_min ? *spec.y_min : f.yt.front();
  f.y1 = spec.y_max ? *spec.y_max : f.yt.back();
  // The legend column widens for long labels (sweep variants), at about 0.62 em a glyph.
  std::size_t longest = 0;
  for (const auto& label : legend_labels(spec)) longest = std::max(longest, label.size());
  const double right = std::max(kRight, 44.0 + 0.62 * kFont * static_cast<double>(longest));
  f.plot = {kLeft, kTop, spec.width_px - kLeft - right, spec.height_px - kTop - kBottom};
  return f;
}

Text label(Vec2 at, std::string text, HAlign h, VAlign v, Role role = Role::kAxis) {
  return Text{at, std::move(text), kFont, kInk, h, v, role};
}

Polyline segment(Vec2 a, Vec2 b, Rgba colour, Role role) {
  return Polyline{{a, b}, Stroke{colour, 1.0, {}}, false, role};
}

// Title, grid, ticks, frame and axis labels.
void draw_axes(render::Scene& scene, const Frame& f, const PlotSpec& spec) {
  const auto& plot = f.plot;
  auto& items = scene.items;
  items.emplace_back(
      Text{{plot.x, 18.0}, spec.title, 13.0, kInk, HAlign::kLeft, VAlign::kBaseline, Role::kTitle});
  const double x_step = f.xt.size() > 1 ? f.xt[1] - f.xt[0] : 1.0;
  const double y_step = f.yt.size() > 1 ? f.yt[1] - f.yt[0] : 1.0;
  for (std::size_t k = 0; k < f.xt.size(); ++k) {
    const double v = f.xt[k];
    const Vec2 p = f.to_px(v, f.y0);
    items.emplace_back(segment({p.x, plot.y}, {p.x, plot.y + plot.h}, kGrid, Role::kDecoration));
    items.emplace_back(
        segment({p.x, plot.y + plot.h}, {p.x, plot.y + plot.h + 4}, kInk, Role::kAxis));
    std::string text =
        spec.x_categories.empty() ? render::tick_label(v, x_step) : spec.x_categories[k];
    items.emplace_back(
        label({p.x, plot.y + plot.h + 16}, std::move(text), HAlign::kCentre, VAlign::kBaseline));
  }
  for (const double v : f.yt) {
    if (v < f.y0 - 1e-9 || v > f.y1 + 1e-9) continue;
    const Vec2 p = f.to_px(f.x0, v);
    items.emplace_back(segment({plot.x, p.y}, {plot.x + plot.w, p.y}, kGrid, Role::kDecoration));
    items.emplace_back(segment({plot.x - 4, p.y}, {plot.x, p.y}, kInk, Role::kAxis));
    items.emplace_back(
        label({plot.x - 7, p.y}, render::tick_label(v, y_step), HAlign::kRight, VAlign::kMiddle));
  }
  items.emplace_back(Polyline{{{plot.x, plot.y},
                               {plot.x + plot.w, plot.y},
                               {plot.x + plot.w, plot.y + plot.h},
                               {plot.x, plot.y + plot.h}},
                              Stroke{kInk, 1.0, {}},
                              true,
                              Role::kAxis});
  items.emplace_back(label({plot.x + plot.w / 2, plot.y + plot.h + 34}, spec.x_label,
                           HAlign::kCentre, VAlign::kBaseline));
  items.emplace_back(
      label({plot.x - 7, plot.y - 8}, spec.y_label, HAlign::kRight, VAlign::kBaseline));
}

Stroke series_stroke(const Series& s) {
  return Stroke{s.colour, 1.6, s.dashed ? std::vector<double>{5.0, 3.0} : std::vector<double>{}};
}

// One polyline per contiguous finite run of each series, clipped to the plot.
void draw_series(render::Scene& scene, const Frame& f, const PlotSpec& spec) {
  scene.items.emplace_back(render::Clip{f.plot});
  for (const auto& s : spec.series) {
    const Stroke stroke = series_stroke(s);
    std::vector<Vec2> run;
    auto flush = [&] {
      if (run.size() == 1)
        run.push_back({run[0].x + 0.5, run[0].y});  // a single point stays visible
      if (!run.empty()) scene.items.emplace_back(Polyline{run, stroke, false, Role::kDecoration});
      run.clear();
    };
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        run.push_back(f.to_px(s.x[i], s.y[i]));
      } else {
        flush();
      }
    }
    flush();
  }
  scene.items.emplace_back(render::Clip{});
}

void draw_legend(render::Scene& scene, const Frame& f, const PlotSpec& spec) {
  double ly = f.plot.y + 8;
  const double lx = f.plot.x + f.plot.w + 10;
  const std::vector<std::string> labels = legend_labels(spec);
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    scene.items.emplace_back(
        Polyline{{{lx, ly}, {lx + 22, ly}}, series_stroke(spec.series[i]), false, Role::kLegend});
    scene.items.emplace_back(
        label({lx + 27, ly}, labels[i], HAlign::kLeft, VAlign::kMiddle, Role::kLegend));
    ly += 16;
  }
}

}  // namespace

PlotWindow plot_window(const PlotSpec& spec) {
  const Frame f = frame_for(spec);
  return {spec.width_px, spec.height_px, f.plot.x, f.plot.y, f.plot.w, f.plot.h, f.x0, f.x1};
}

render::Scene compose_plot(const PlotSpec& spec) {
  const Frame f = frame_for(spec);
  render::Scene scene;
  scene.width_px = spec.width_px;
  scene.height_px = spec.height_px;
  draw_axes(scene, f, spec);
  draw_series(scene, f, spec);
  draw_legend(scene, f, spec);
  return scene;
}

std::string plot_svg(const PlotSpec& spec) {
  return render::encode_cairo(compose_plot(spec), render::FileFormat::kSvg);
}

std::string plot_svg_inline(const PlotSpec& spec, std::string_view id_prefix) {
  const std::string svg = plot_svg(spec);
  const auto at = svg.find("<svg");
  std::string_view rest =
      at == std::string::npos ? std::string_view(svg) : std::string_view(svg).substr(at);
  // The three forms Cairo's SVG surface writes: the id itself, an xlink:href to it and
  // a url() in a clip-path, mask or fill.
  static constexpr std::array<std::string_view, 3> kForms = {"id=\"", "href=\"#", "url(#"};
  std::string out;
  out.reserve(rest.size() + rest.size() / 16);
  while (!rest.empty()) {
    std::size_t next = std::string_view::npos, length = 0;
    for (const auto form : kForms) {
      const auto k = rest.find(form);
      if (k < next) next = k, length = form.size();
    }
    if (next == std::string_view::npos) {
      out += rest;
      break;
    }
    out += rest.substr(0, next + length);
    out += id_prefix;
    rest.remove_prefix(next + length);
  }
  return out;
}

namespace {

// What every plot of a run shares: the time axis and the MEVs in scenario order (index
// into step.vehicles, palette colour by position).
struct PlotAxes {
  std::vector<double> t;
  std::vector<std::size_t> mev_index;
  std::vector<std::string> mev_id;
};

PlotAxes plot_axes(const record::RunRecord& run) {
  PlotAxes axes;
  axes.t.reserve(run.steps.size());
  for (const auto& s : run.steps) axes.t.push_back(s.t_s);
  if (!run.steps.empty()) {
    const auto& first = run.steps.front().vehicles;
    for (std::size_t i = 0; i < first.size(); ++i) {
      if (first[i].spec.kind == record::VehicleKind::kMev) {
        axes.mev_index.push_back(i);
        axes.mev_id.push_back(first[i].spec.id);
      }
    }
  }
  return axes;
}

// One series per MEV of `value` of its vehicle at every step.
template <typename Value>
std::vector<Series> per_mev(const record::RunRecord& run, const PlotAxes& axes, Value value,
                            bool dashed = false, const std::string& suffix = "") {
  std::vector<Series> out;
  for (std::size_t m = 0; m < axes.mev_index.size(); ++m) {
    Series s;
    s.label = axes.mev_id[m] + suffix;
    s.colour = render::mev_colour(static_cast<int>(m));
    s.dashed = dashed;
    s.x = axes.t;
    for (const auto& step : run.steps) {
      const std::size_t i = axes.mev_index[m];
      s.y.push_back(i < step.vehicles.size() ? value(step.vehicles[i])
                                             : std::numeric_limits<double>::quiet_NaN());
    }
    out.push_back(std::move(s));
  }
  return out;
}

NamedPlot named_plot(std::string stem, std::string title, std::string y_label,
                     std::vector<Series> series) {
  PlotSpec spec;
  spec.title = std::move(title);
  spec.x_label = "time (s)";
  spec.y_label = std::move(y_label);
  spec.series = std::move(series);
  return {std::move(stem), std::move(spec)};
}

NamedPlot separation_plot(const record::RunRecord& run, const PlotAxes& axes) {
  Series s;
  s.label = "min gap";
  s.colour = {40, 40, 40, 255};
  s.x = axes.t;
  s.y = min_separation_series(run);
  std::vector<Series> series{std::move(s)};
  NamedPlot plot = named_plot("separation", "Minimum separation (rectangle gap, pairs with an MEV)",
                              "m", std::move(series));
  plot.spec.y_min = 0.0;
  return plot;
}

// TTC and THW as the outcome table's minima take them (criticality_over_time); a gap
// where one is undefined. Above kCriticalityPlotMaxS (a slow approach has a TTC of
// minutes) the line leaves the top, so the seconds that matter keep the height.
template <typename Measure>
NamedPlot criticality_plot(const PlotAxes& axes,
                           const std::vector<std::vector<StepCriticality>>& over_time,
                           std::string stem, std::string title, Measure measure, bool threshold) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto& t = axes.t;
  std::vector<Series> series;
  double highest = 0.0;
  for (std::size_t m = 0; m < axes.mev_index.size(); ++m) {
    Series s;
    s.label = axes.mev_id[m];
    s.colour = render::mev_colour(static_cast<int>(m));
    s.x = t;
    for (const auto& step : over_time) {
      const std::optional<double> v = m < step.size() ? measure(step[m]) : std::nullopt;
      s.y.push_back(v ? *v : nan);
      if (v) highest = std::max(highest, *v);
    }
    series.push_back(std::move(s));
  }
  if (threshold) {
    Series s;
    s.label = fmt::format("{:g} s", kTtcThresholdS);
    s.colour = {120, 120, 120, 255};
    s.dashed = true;
    s.x = {t.empty() ? 0.0 : t.front(), t.empty() ? 1.0 : t.back()};
    s.y = {kTtcThresholdS, kTtcThresholdS};
    series.push_back(std::move(s));
  }
  NamedPlot plot = named_plot(std::move(stem), std::move(title), "s", std::move(series));
  plot.spec.y_min = 0.0;
  plot.spec.y_max =
      std::min(kCriticalityPlotMaxS, std::max(highest, threshold ? 2 * kTtcThresholdS : 1.0));
  return plot;
}

NamedPlot cost_plot(const record::RunRecord& run, const PlotAxes& axes) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // On log10(1 + cost): one collision in the prediction costs tens of thousands and
  // would flatten every other step on a linear axis.
  const auto log_cost = [](double c) {
    return c >= 0.0 ? std::log10(1.0 + c) : std::numeric_limits<double>::quiet_NaN();
  };
  auto planned = per_mev(
      run, axes,
      [&](const record::VehicleRecord& v) { return v.planned ? log_cost(v.planned->cost) : nan; },
      false, " planned");
  auto desired = per_mev(
      run, axes,
      [&](const record::VehicleRecord& v) { return v.desired ? log_cost(v.desired->cost) : nan; },
      true, " desired");
  std::vector<Series> series;
  for (std::size_t m = 0; m < planned.size(); ++m) {
    series.push_back(std::move(planned[m]));
    series.push_back(std::move(desired[m]));
  }
  NamedPlot plot = named_plot("cost", "Planned (solid) vs desired (dashed) cost", "log10(1 + cost)",
                              std::move(series));
  plot.spec.y_min = 0.0;
  return plot;
}

}  // namespace

std::vector<NamedPlot> run_plots(const record::RunRecord& run) {
  const PlotAxes axes = plot_axes(run);
  std::vector<NamedPlot> plots;
  plots.push_back(
      named_plot("speed", "Speed", "m/s",
                 per_mev(run, axes, [](const record::VehicleRecord& v) { return v.state.speed; })));
  plots.push_back(
      named_plot("y", "Lateral position y", "m",
                 per_mev(run, axes, [](const record::VehicleRecord& v) { return v.state.y; })));
  plots.push_back(
      named_plot("accel", "Longitudinal acceleration", "m/s\u00b2",
                 per_mev(run, axes, [](const record::VehicleRecord& v) { return v.state.accel; })));
  plots.push_back(separation_plot(run, axes));
  const auto over_time = criticality_over_time(run);
  plots.push_back(criticality_plot(
      axes, over_time, "ttc", "Time-to-collision to the vehicle ahead in the lane",
      [](const StepCriticality& c) { return c.ttc_s; }, true));
  plots.push_back(criticality_plot(
      axes, over_time, "thw", "Time headway to the vehicle ahead in the lane",
      [](const StepCriticality& c) { return c.thw_s; }, false));
  plots.push_back(cost_plot(run, axes));
  plots.push_back(
      named_plot("importance", "Importance K", "K",
                 per_mev(run, axes, [](const record::VehicleRecord& v) { return v.importance; })));
  return plots;
}

}  // namespace dvp::reports
