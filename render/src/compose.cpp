// The figure composer (Fig. 1-5 style). Everything here is in pixels once the
// ViewTransform has mapped the world; backends see only the primitives.
#include "dvp/render/compose.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/record/geometry.hpp"
#include "dvp/render/hud.hpp"
#include "dvp/render/ticks.hpp"
#include "font.hpp"

namespace dvp::render {
namespace {

constexpr Rgba kBlack{0, 0, 0, 255};
constexpr Rgba kAxisColour{40, 40, 40, 255};
constexpr Rgba kRoadSurface{236, 236, 236, 255};
constexpr Rgba kRoadEdge{30, 30, 30, 255};
constexpr Rgba kLaneMarking{120, 120, 120, 255};
constexpr Rgba kObstacleFill{77, 77, 77, 255};
constexpr Rgba kObstacleText{255, 255, 255, 255};
constexpr Rgba kHdvFill{190, 190, 190, 255};
constexpr Rgba kHdvStroke{85, 85, 85, 255};
constexpr Rgba kHdvPrediction{150, 150, 150, 255};
constexpr Rgba kCollisionRed{200, 0, 0, 255};  // readable marks only
// Behind a label drawn outside any body ("collided"): marks passing under it are veiled.
constexpr Rgba kLabelHalo{255, 255, 255, 220};

// Lane markings: 3 m painted, 3 m gap, anchored to the road (x = 0), not the view.
constexpr double kDashOn_m = 3.0;
constexpr double kDashOff_m = 3.0;

Rgba tint(Rgba c, double amount) {  // mix with white; amount 1 = the colour itself
  auto mix = [&](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(255.0 - (255.0 - v) * amount));
  };
  return {mix(c.r), mix(c.g), mix(c.b), 255};
}

const record::StepRecord& step_record(const record::RunRecord& run, int step) {
  if (step >= 0 && static_cast<std::size_t>(step) < run.steps.size() &&
      run.steps[step].step == step) {
    return run.steps[step];
  }
  for (const auto& s : run.steps) {
    if (s.step == step) return s;
  }
  const int last = run.steps.empty() ? -1 : run.steps.back().step;
  throw InputError(fmt::format("step {}", step),
                   run.steps.empty() ? std::string("the run has no steps")
                                     : fmt::format("not in the run (steps 0..{})", last));
}

bool is_stationary(const record::RunRecord& run, const std::string& id) {
  for (const auto& s : run.steps) {
    for (const auto& v : s.vehicles) {
      if (v.spec.id == id && std::abs(v.state.speed) > 0.01) return false;
    }
  }
  return true;
}

struct Metrics {
  double header_h, left_w, bottom_h, right_w;
};

Metrics metrics(const Style& style) {
  const double f = style.font_px;
  return {std::round(f * 1.9), std::round(f * 3.0), std::round(f * 2.0), std::round(f * 1.2)};
}

Polyline line(Vec2 a, Vec2 b, Stroke s, Role role) {
  return Polyline{{a, b}, std::move(s), false, role};
}

}  // namespace

Rgba mev_colour(int mev_index) {
  // Okabe & Ito (2008): blue, vermillion, bluish green, reddish purple, orange, sky
  // blue, yellow (last: weakest on white), black.
  static constexpr std::array<Rgba, 8> kPalette{{{0, 114, 178, 255},
                                                 {213, 94, 0, 255},
                                                 {0, 158, 115, 255},
                                                 {204, 121, 167, 255},
                                                 {230, 159, 0, 255},
                                                 {86, 180, 233, 255},
                                                 {240, 228, 66, 255},
                                                 {0, 0, 0, 255}}};
  const auto n = static_cast<int>(kPalette.size());
  return kPalette[static_cast<std::size_t>(((mev_index % n) + n) % n)];
}

record::View fit_view(const record::RunRecord& run, int first_step, int last_step) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  double y0 = run.scenario.road.y_min_m(), y1 = run.scenario.road.y_max_m();
  auto add = [&](double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  for (const auto& s : run.steps) {
    if (s.step < first_step || (last_step >= 0 && s.step > last_step)) continue;
    for (const auto& v : s.vehicles) {
      for (const auto& c : record::corners(record::vehicle_box(v.spec, v.state))) add(c.x(), c.y());
      for (const auto* t : {&v.planned, &v.desired}) {
        if (!t->has_value()) continue;
        for (const auto& p : (*t)->points) add(p.x, p.y);
      }
    }
  }
  if (!std::isfinite(x0)) {  // no vehicles: the first 50 m of road
    x0 = 0.0;
    x1 = 50.0;
  }
  constexpr double kMarginX_m = 1.5, kMarginY_m = 0.6;
  return {x0 - kMarginX_m, x1 + kMarginX_m, y0 - kMarginY_m, y1 + kMarginY_m};
}

record::View resolve_view(const record::RunRecord& run, const Style& style) {
  if (style.view) return *style.view;
  if (run.scenario.view) return *run.scenario.view;
  return fit_view(run);
}

ViewTransform ViewTransform::fit(const record::View& view, const RectPx& plot) {
  ViewTransform t;
  t.plot = plot;
  const double w_m = std::max(view.x_max_m - view.x_min_m, 1e-6);
  const double h_m = std::max(view.y_max_m - view.y_min_m, 1e-6);
  t.scale_px_per_m = std::min(plot.w / w_m, plot.h / h_m);
  const double shown_w = plot.w / t.scale_px_per_m, shown_h = plot.h / t.scale_px_per_m;
  t.x0_m = (view.x_min_m + view.x_max_m) / 2.0 - shown_w / 2.0;
  t.y1_m = (view.y_min_m + view.y_max_m) / 2.0 + shown_h / 2.0;
  return t;
}

record::View ViewTransform::visible() const {
  return {x0_m, x0_m + plot.w / scale_px_per_m, y1_m - plot.h / scale_px_per_m, y1_m};
}

RectPx plot_area(const RectPx& panel, const Style& style) {
  const Metrics m = metrics(style);
  const double x = std::round(panel.x + m.left_w), y = std::round(panel.y + m.header_h);
  const double r = std::round(panel.x + panel.w - m.right_w),
               b = std::round(panel.y + panel.h - m.bottom_h);
  return {x, y, std::max(1.0, r - x), std::max(1.0, b - y)};
}

double text_width_px(const std::string& utf8, double size_px) {
  return font::layout(utf8, size_px).advance_px;
}

RectPx text_box_px(const Text& text) { return font::box(text); }

bool view_is_fitted(const record::RunRecord& run, const Style& style) {
  return !style.view && !run.scenario.view;
}

int fitted_height_px(const record::RunRecord& run, const record::View& view, const Style& style) {
  constexpr double kProbe = 1000.0;
  const RectPx plot = plot_area({0.0, 0.0, static_cast<double>(style.width_px), kProbe}, style);
  const double w_m = std::max(view.x_max_m - view.x_min_m, 1e-6);
  const double h_m = std::max(view.y_max_m - view.y_min_m, 1e-6);
  const double plot_h = std::ceil(plot.w * h_m / w_m);
  const double h = plot_h + (kProbe - plot.h) + hud_height_px(run, style);
  // Even, so a video of such frames needs no padding.
  const int even = std::max(2, static_cast<int>(std::ceil(h / 2.0)) * 2);
  return std::min(style.height_px, even);
}

std::vector<std::string> wrap_text(const std::string& utf8, double size_px, double max_width_px) {
  std::vector<std::string> lines;
  std::string current;
  std::size_t i = 0;
  while (i < utf8.size()) {
    const std::size_t j = std::min(utf8.find(' ', i), utf8.size());
    const std::string word = utf8.substr(i, j - i);
    const std::string trial = current.empty() ? word : current + " " + word;
    if (!current.empty() && text_width_px(trial, size_px) > max_width_px) {
      lines.push_back(current);
      current = word;
    } else {
      current = trial;
    }
    i = j + 1;
  }
  if (!current.empty()) lines.push_back(current);
  return lines;
}

namespace {

// One panel being drawn: its items, its road-to-pixel transform and the sizes of its
// marks, shared by the layers below (drawn in this order: road, bodies, predictions,
// labels, then axes and header outside the clip).
struct Panel {
  std::vector<Primitive>& items;
  const RectPx plot;
  const ViewTransform tf;
  const record::View shown;  // the road window actually visible
  const double s;            // px per metre
  const double marker_px;
  const double marker_line;
  const double cross_px;  // half side of a desired cross
  const double label_px;
  const bool readable;

  Panel(std::vector<Primitive>& out, const record::View& view, const RectPx& panel,
        const Style& style)
      : items(out),
        plot(plot_area(panel, style)),
        tf(ViewTransform::fit(view, plot)),
        shown(tf.visible()),
        s(tf.scale_px_per_m),
        marker_px(style.readable_marks ? std::clamp(0.22 * s, 2.5, 7.0)
                                       : std::clamp(0.2 * s, 2.5, 6.0)),
        marker_line(style.readable_marks ? 1.6
                    : marker_px > 4.0    ? 1.5
                                         : 1.2),
        // Readable: a cross a third larger than the circle, so one over the other shows both.
        cross_px(style.readable_marks ? marker_px * 1.35 : marker_px),
        label_px(std::clamp(0.9 * s, 9.0, style.font_px)),
        readable(style.readable_marks) {}
};

struct Body {
  const record::VehicleRecord* v;
  Rgba colour;
  bool obstacle;
};

std::vector<Body> bodies_of(const record::RunRecord& run, const record::StepRecord& rec) {
  std::vector<Body> bodies;
  int mev_index = 0;
  for (const auto& v : rec.vehicles) {
    if (v.spec.kind == record::VehicleKind::kMev) {
      bodies.push_back({&v, mev_colour(mev_index++), false});
    } else {
      bodies.push_back({&v, kHdvStroke, is_stationary(run, v.spec.id)});
    }
  }
  return bodies;
}

// Road: surface, dashed lane markings, solid edges.
void draw_road(Panel& p, const record::Road& road) {
  const Vec2 top = p.tf.to_px(p.shown.x_min_m, road.y_max_m());
  const Vec2 bottom = p.tf.to_px(p.shown.x_max_m, road.y_min_m());
  p.items.push_back(FilledRect{
      {top.x, top.y, bottom.x - top.x, bottom.y - top.y}, kRoadSurface, Role::kRoadSurface});
  const double period = kDashOn_m + kDashOff_m;
  const double x_start = std::floor(p.shown.x_min_m / period) * period;
  for (int lane = 1; lane < road.lanes; ++lane) {
    const double y = lane * road.lane_width_m;
    p.items.push_back(line(p.tf.to_px(x_start, y), p.tf.to_px(p.shown.x_max_m + period, y),
                           Stroke{kLaneMarking, 1.3, {kDashOn_m * p.s, kDashOff_m * p.s}},
                           Role::kLaneMarking));
  }
  for (const double y : {road.y_min_m(), road.y_max_m()}) {
    p.items.push_back(line(p.tf.to_px(p.shown.x_min_m, y), p.tf.to_px(p.shown.x_max_m, y),
                           Stroke{kRoadEdge, 2.0, {}}, Role::kRoadEdge));
  }
}

// Bodies: oriented rectangles of real length and width, a dashed mark when collided.
// Where each moving vehicle has been over the last trail_s seconds: its centre at every
// recorded step, oldest first, cut into kTrailBands polylines by age, fainter the older,
// under the bodies. A band ends at the next one's first point, so the trail is unbroken.
// A stationary obstacle has no trail.
void draw_trails(Panel& p, const record::RunRecord& run, int step, const std::vector<Body>& bodies,
                 double trail_s) {
  if (!(trail_s > 0.0)) return;
  const double now = step_record(run, step).t_s;
  for (const Body& body : bodies) {
    if (body.obstacle) continue;
    std::vector<std::pair<int, Vec2>> path;  // (age band, pixel), newest first
    for (int i = step; i >= 0; --i) {
      const record::StepRecord& rec = step_record(run, i);
      const double age = now - rec.t_s;
      if (age > trail_s * (1.0 + 1e-9)) break;
      const auto it = std::find_if(
          rec.vehicles.begin(), rec.vehicles.end(),
          [&](const record::VehicleRecord& v) { return v.spec.id == body.v->spec.id; });
      if (it == rec.vehicles.end()) break;
      const int band = std::min(static_cast<int>(age / trail_s * kTrailBands), kTrailBands - 1);
      path.emplace_back(band, p.tf.to_px(it->state.x, it->state.y));
    }
    std::reverse(path.begin(), path.end());
    for (std::size_t i = 0; i < path.size();) {
      const int band = path[i].first;
      std::vector<Vec2> points;
      for (; i < path.size() && path[i].first == band; ++i) points.push_back(path[i].second);
      if (i < path.size()) points.push_back(path[i].second);
      if (points.size() < 2) continue;
      Rgba colour = body.colour;
      colour.a = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - (band + 0.5) / kTrailBands)));
      p.items.push_back(Polyline{std::move(points), Stroke{colour, 3.0, {}}, false, Role::kTrail});
    }
  }
}

void draw_bodies(Panel& p, const std::vector<Body>& bodies) {
  for (const auto& b : bodies) {
    const auto& v = *b.v;
    Box box;
    box.centre = p.tf.to_px(v.state.x, v.state.y);
    box.length_px = v.spec.length_m * p.s;
    box.width_px = v.spec.width_m * p.s;
    box.angle_rad = -v.state.heading;
    if (v.spec.kind == record::VehicleKind::kMev) {
      box.fill = tint(b.colour, 0.3);
      // A non-cooperative MEV (IV.A) is outlined dashed and labelled "nc".
      box.stroke =
          Stroke{b.colour, 2.0,
                 v.spec.cooperating() ? std::vector<double>{} : std::vector<double>{5.0, 3.0}};
      box.role = Role::kVehicle;
    } else if (b.obstacle) {
      box.fill = kObstacleFill;
      box.stroke = Stroke{kBlack, 2.0, {}};
      box.role = Role::kObstacle;
    } else {
      box.fill = kHdvFill;
      box.stroke = Stroke{kHdvStroke, 2.0, {}};
      box.role = Role::kVehicle;
    }
    p.items.push_back(box);
    if (v.collided) {
      Box mark = box;
      mark.length_px += 0.8 * p.s;
      mark.width_px += 0.8 * p.s;
      mark.fill.reset();
      mark.stroke = Stroke{p.readable ? kCollisionRed : kBlack, 3.0, {6.0, 4.0}};
      mark.role = Role::kCollisionMark;
      p.items.push_back(mark);
    }
  }
}

// Which marks of one trajectory are drawn. None inside the vehicle's own rectangle: point 0
// is the vehicle's centre and the first few lie on its body, over its label. None closer
// than a mark's diameter to the last one drawn: a near-stopped vehicle's points all lie
// on one spot, and drawn they would be a blob rather than a path.
class MarkThinner {
 public:
  MarkThinner(const record::VehicleRecord& v, double diameter_px)
      : v_(v),
        cos_(std::cos(v.state.heading)),
        sin_(std::sin(v.state.heading)),
        min_px_(diameter_px) {}

  bool keep(const record::Point& q, Vec2 px) {
    const double dx = q.x - v_.state.x, dy = q.y - v_.state.y;
    const double along = dx * cos_ + dy * sin_, across = -dx * sin_ + dy * cos_;
    if (std::abs(along) <= v_.spec.length_m / 2.0 && std::abs(across) <= v_.spec.width_m / 2.0)
      return false;
    if (any_ && std::hypot(px.x - last_.x, px.y - last_.y) < min_px_) return false;
    any_ = true;
    last_ = px;
    return true;
  }

 private:
  const record::VehicleRecord& v_;
  double cos_, sin_, min_px_;
  bool any_ = false;  // a mark drawn yet, at last_
  Vec2 last_;
};

// Predictions: when asked, each moving HDV's forecast as the planners used it (II.F,
// recorded by the simulator), then each MEV's desired crosses and planned circles.
void draw_predictions(Panel& p, const std::vector<Body>& bodies, const Style& style) {
  if (style.show_hdv_predictions) {
    for (const auto& b : bodies) {
      const auto& v = *b.v;
      if (v.spec.kind != record::VehicleKind::kHdv || b.obstacle || !v.forecast) continue;
      MarkThinner thin(v, 2.0 * p.marker_px * 0.6);
      for (const auto& q : *v.forecast) {
        const Vec2 at = p.tf.to_px(q.x, q.y);
        if (!thin.keep(q, at)) continue;
        p.items.push_back(
            Circle{at, p.marker_px * 0.6, std::nullopt, kHdvPrediction, Role::kHdvPrediction});
      }
    }
  }
  int receivers = 0;  // cooperating MEVs: each hears every other's broadcast
  for (const auto& b : bodies) receivers += b.v->spec.cooperating();
  for (const auto& b : bodies) {
    const auto& v = *b.v;
    Stroke stroke{b.colour, p.marker_line, {}};
    // A broadcast the V2V link lost on its way to some receivers is drawn
    // faded, down to a quarter of its opacity when nobody got it.
    if (!v.lost_by.empty() && receivers > 1) {
      const double got = 1.0 - static_cast<double>(v.lost_by.size()) / (receivers - 1);
      stroke.color.a = static_cast<std::uint8_t>(
          std::lround(stroke.color.a * (0.25 + 0.75 * std::clamp(got, 0.0, 1.0))));
    }
    if (v.desired) {
      const auto& d = v.desired->points;
      MarkThinner thin(v, 2.0 * p.cross_px);
      for (std::size_t i = 0; i < d.size(); ++i) {
        // Readable marks: where desire and plan coincide the circle alone stands for both.
        if (p.readable && v.planned && i < v.planned->points.size() &&
            same_mark(d[i], v.planned->points[i])) {
          continue;
        }
        const Vec2 at = p.tf.to_px(d[i].x, d[i].y);
        if (thin.keep(d[i], at))
          p.items.push_back(Cross{at, p.cross_px, stroke, Role::kDesiredPoint});
      }
    }
    if (v.planned) {
      MarkThinner thin(v, 2.0 * p.marker_px);
      for (const auto& q : v.planned->points) {
        const Vec2 at = p.tf.to_px(q.x, q.y);
        if (thin.keep(q, at))
          p.items.push_back(Circle{at, p.marker_px, stroke, std::nullopt, Role::kPlannedPoint});
      }
    }
  }
}

// The background of a label: a box of `fill` a little larger than the text, so another
// vehicle's marks passing under the label do not cross its letters. Every halo goes
// before every label text, so a neighbour's halo never covers a label either.
void push_halo(Panel& p, std::vector<Text>& texts, const Text& text, Rgba fill) {
  const RectPx r = text_box_px(text);
  const double pad = std::max(1.0, 0.15 * text.size_px);
  Box halo;
  halo.centre = {r.x + r.w / 2.0, r.y + r.h / 2.0};
  halo.length_px = r.w + 2.0 * pad;
  halo.width_px = r.h;
  halo.fill = fill;
  halo.role = Role::kVehicleLabel;
  p.items.push_back(halo);
  texts.push_back(text);
}

// Labels after every body and trajectory of the panel, each on its halo, so nothing
// covers them.
void draw_labels(Panel& p, const std::vector<Body>& bodies) {
  std::vector<Text> texts;
  for (const auto& b : bodies) {
    const auto& v = *b.v;
    const Vec2 c = p.tf.to_px(v.state.x, v.state.y);
    const Rgba colour = b.obstacle ? kObstacleText : kBlack;
    const bool non_cooperative = v.spec.kind == record::VehicleKind::kMev && !v.spec.cooperating();
    // The body's own fill: the halo vanishes on the body and hides the marks beside it.
    Rgba halo = v.spec.kind == record::VehicleKind::kMev ? tint(b.colour, 0.3)
                : b.obstacle                             ? kObstacleFill
                                                         : kHdvFill;
    halo.a = 220;
    push_halo(p, texts,
              Text{c, non_cooperative ? v.spec.id + " nc" : v.spec.id, p.label_px, colour,
                   HAlign::kCentre, VAlign::kMiddle, Role::kVehicleLabel},
              halo);
    if (v.collided) {
      const double above = (std::max(v.spec.length_m, v.spec.width_m) / 2.0 + 0.6) * p.s;
      push_halo(p, texts,
                Text{{c.x, c.y - above},
                     "collided",
                     p.label_px,
                     p.readable ? kCollisionRed : kBlack,
                     HAlign::kCentre,
                     VAlign::kBottom,
                     Role::kCollisionMark},
                kLabelHalo);
    }
  }
  for (auto& t : texts) p.items.push_back(std::move(t));
}

bool boxes_meet(const RectPx& a, const RectPx& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

// Axes: frame, ticks in metres, unit labels. "x [m]" sits at the right end of the tick
// row and "y [m]" above the y tick column; a tick label that would touch either is left
// out (its tick stays), so the unit never runs into a number.
void draw_axes(Panel& p, const RectPx& panel, const Style& style) {
  const RectPx& plot = p.plot;
  const double f = style.font_px;
  const double tick_px = std::round(f * 0.35);
  const Stroke axis{kAxisColour, 1.0, {}};
  auto axis_text = [&](Vec2 at, std::string label, HAlign h, VAlign v) {
    return Text{at, std::move(label), f * 0.85, kAxisColour, h, v, Role::kAxis};
  };
  const Text x_unit = axis_text({plot.x + plot.w, plot.y + plot.h + tick_px + 1.0}, "x [m]",
                                HAlign::kRight, VAlign::kTop);
  const Text y_unit =
      axis_text({panel.x + 2.0, plot.y - f * 0.45}, "y [m]", HAlign::kLeft, VAlign::kBaseline);
  std::vector<RectPx> units;
  for (const Text* t : {&x_unit, &y_unit}) {
    RectPx r = text_box_px(*t);
    const double gap = 0.3 * f;  // at least this much space between a unit and a number
    units.push_back({r.x - gap, r.y, r.w + 2.0 * gap, r.h});
  }
  auto tick_text = [&](Vec2 at, std::string label, HAlign h, VAlign v) {
    const Text t = axis_text(at, std::move(label), h, v);
    const RectPx r = text_box_px(t);
    if (std::none_of(units.begin(), units.end(), [&](const RectPx& u) { return boxes_meet(r, u); }))
      p.items.push_back(t);
  };
  p.items.push_back(Polyline{{{plot.x, plot.y},
                              {plot.x + plot.w, plot.y},
                              {plot.x + plot.w, plot.y + plot.h},
                              {plot.x, plot.y + plot.h}},
                             axis,
                             true,
                             Role::kAxis});
  const double step_m = nice_step(std::max(110.0 / p.s, 1e-3));
  for (double x = std::ceil(p.shown.x_min_m / step_m) * step_m; x <= p.shown.x_max_m + 1e-9;
       x += step_m) {
    const Vec2 q = p.tf.to_px(x, p.shown.y_min_m);
    p.items.push_back(
        line({q.x, plot.y + plot.h}, {q.x, plot.y + plot.h + tick_px}, axis, Role::kAxis));
    tick_text({q.x, plot.y + plot.h + tick_px + 1.0}, tick_label(x, step_m), HAlign::kCentre,
              VAlign::kTop);
  }
  const double ystep_m = nice_step(std::max(f * 1.8 / p.s, 1e-3));
  for (double y = std::ceil(p.shown.y_min_m / ystep_m) * ystep_m; y <= p.shown.y_max_m + 1e-9;
       y += ystep_m) {
    const Vec2 q = p.tf.to_px(p.shown.x_min_m, y);
    p.items.push_back(line({plot.x - tick_px, q.y}, {plot.x, q.y}, axis, Role::kAxis));
    tick_text({plot.x - tick_px - 2.0, q.y}, tick_label(y, ystep_m), HAlign::kRight,
              VAlign::kMiddle);
  }
  p.items.push_back(x_unit);
  p.items.push_back(y_unit);
}

// Header: step/time label at the left, legend at the right.
// The header line (title, step, time) at the top left and the legend at the top right.
// Where both do not fit, the title goes first, then the legend: the step and time are
// what a frame is read by.
void draw_header(Panel& p, const Style& style, const std::string& header) {
  const RectPx& plot = p.plot;
  const double f = style.font_px;
  const double baseline = plot.y - f * 0.45;
  const double lf = f * 0.9;
  const double r = std::clamp(f * 0.3, 3.0, 6.0);
  const std::string desired = style.readable_marks ? "desired (where \u2260 planned)" : "desired";
  // The legend, right to left: "desired", its cross, "planned", its circle.
  const double desired_x = plot.x + plot.w - text_width_px(desired, lf);
  const double cross_x = desired_x - (r + f * 0.35);
  const double planned_x = cross_x - (r + f * 1.2 + text_width_px("planned", lf));
  const double circle_x = planned_x - (r + f * 0.35);
  const double header_x = plot.x + f * 0.5;
  const double room = circle_x - r - f - header_x;
  std::string text = header;
  bool legend = style.show_legend;
  if (legend && text_width_px(text, f) > room) {
    const auto step_at = text.find("step ");
    if (step_at != std::string::npos) text = text.substr(step_at);
    legend = text_width_px(text, f) <= room;
  }
  p.items.push_back(Text{
      {header_x, baseline}, text, f, kBlack, HAlign::kLeft, VAlign::kBaseline, Role::kStepLabel});
  if (!legend) return;
  const Stroke mark{kAxisColour, 1.5, {}};
  p.items.push_back(Text{{desired_x, baseline},
                         desired,
                         lf,
                         kAxisColour,
                         HAlign::kLeft,
                         VAlign::kBaseline,
                         Role::kLegend});
  p.items.push_back(Cross{{cross_x, baseline - lf * 0.36}, r, mark, Role::kLegend});
  p.items.push_back(Text{{planned_x, baseline},
                         "planned",
                         lf,
                         kAxisColour,
                         HAlign::kLeft,
                         VAlign::kBaseline,
                         Role::kLegend});
  p.items.push_back(Circle{{circle_x, baseline - lf * 0.36}, r, mark, std::nullopt, Role::kLegend});
}

}  // namespace

void compose_panel(Scene& scene, const record::RunRecord& run, int step, const record::View& view,
                   const RectPx& panel, const Style& style, const std::string& header) {
  const record::StepRecord& rec = step_record(run, step);
  Panel p(scene.items, view, panel, style);
  const std::vector<Body> bodies = bodies_of(run, rec);
  p.items.push_back(Clip{p.plot});
  draw_road(p, run.scenario.road);
  draw_trails(p, run, step, bodies, style.trail_s);
  draw_bodies(p, bodies);
  draw_predictions(p, bodies, style);
  draw_labels(p, bodies);
  p.items.push_back(Clip{std::nullopt});
  draw_axes(p, panel, style);
  draw_header(p, style, header);
}

Scene compose(const record::RunRecord& run, int step, const Style& style) {
  const record::StepRecord& rec = step_record(run, step);
  if (style.width_px <= 0 || style.height_px <= 0) {
    throw InputError("size",
                     fmt::format("{}x{} is not a positive size", style.width_px, style.height_px));
  }
  const record::View view = resolve_view(run, style);
  Style frame = style;
  if (view_is_fitted(run, style)) frame.height_px = fitted_height_px(run, view, style);
  Scene scene;
  scene.width_px = frame.width_px;
  scene.height_px = frame.height_px;
  const std::string& title = run.scenario.title.empty() ? run.scenario.name : run.scenario.title;
  std::string header = fmt::format("step {}   t = {:.2f} s", rec.step, rec.t_s);
  if (style.show_title && !title.empty()) header = title + "   " + header;
  const double hud_h =
      std::min(hud_height_px(run, frame), static_cast<double>(frame.height_px) / 2.0);
  const double panel_h = static_cast<double>(frame.height_px) - hud_h;
  compose_panel(scene, run, step, view, {0.0, 0.0, static_cast<double>(frame.width_px), panel_h},
                frame, header);
  if (hud_h > 0.0)
    compose_hud(scene, rec, {0.0, panel_h, static_cast<double>(frame.width_px), hud_h}, frame);
  return scene;
}

Scene compose_figure(const FigureSpec& figure, const Style& style) {
  if (figure.panels.empty()) throw InputError("figure", "has no panels");
  record::View view;
  if (figure.view) {
    view = *figure.view;
  } else {
    bool first = true;
    for (const auto& p : figure.panels) {
      const record::View v = fit_view(*p.run, p.step, p.step);
      if (first) {
        view = v;
        first = false;
      } else {
        view = {std::min(view.x_min_m, v.x_min_m), std::max(view.x_max_m, v.x_max_m),
                std::min(view.y_min_m, v.y_min_m), std::max(view.y_max_m, v.y_max_m)};
      }
    }
    // A fitted window is at least 4:1, so a few metres of road do not make a
    // page-high panel.
    if (const double min_w = 4.0 * (view.y_max_m - view.y_min_m);
        view.x_max_m - view.x_min_m < min_w) {
      const double c = (view.x_min_m + view.x_max_m) / 2.0;
      view.x_min_m = c - min_w / 2.0;
      view.x_max_m = c + min_w / 2.0;
    }
  }
  const Metrics m = metrics(style);
  const double width = figure.width_px;
  const double plot_w = std::round(width - m.left_w) - m.right_w;
  const double plot_h =
      std::ceil(plot_w * (view.y_max_m - view.y_min_m) / (view.x_max_m - view.x_min_m));
  const double panel_h = plot_h + m.header_h + m.bottom_h;
  const double caption_px = style.font_px * 1.1;
  const double caption_margin = style.font_px;
  const auto lines = wrap_text(figure.caption, caption_px, width - 2 * caption_margin);
  const double line_h = std::round(caption_px * 1.4);
  const double caption_h = lines.empty() ? 0.0 : lines.size() * line_h + caption_margin;

  Scene scene;
  scene.width_px = static_cast<int>(width);
  scene.height_px = static_cast<int>(std::ceil(panel_h * static_cast<double>(figure.panels.size()) +
                                               caption_h + caption_margin * 0.5));
  Style panel_style = style;
  panel_style.show_title = false;
  double y = 0.0;
  for (const auto& p : figure.panels) {
    compose_panel(scene, *p.run, p.step, view, {0.0, y, width, panel_h}, panel_style, p.header);
    panel_style.show_legend = false;  // once, in the top panel, as a key for them all
    y += panel_h;
  }
  y += caption_margin * 0.5;
  for (const auto& l : lines) {
    y += line_h;
    scene.items.push_back(Text{{caption_margin, y - line_h * 0.3},
                               l,
                               caption_px,
                               kBlack,
                               HAlign::kLeft,
                               VAlign::kBaseline,
                               Role::kCaption});
  }
  return scene;
}

}  // namespace dvp::render
