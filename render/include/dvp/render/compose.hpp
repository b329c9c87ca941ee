#pragma once
// The figure composer: one step of a run -> a Scene in the paper's figure style
// (Fig. 1-5: X right, Y up, equal scale; solid road edges, dashed lane markings; each
// vehicle an oriented rectangle of its real size; planned points as circles, desired
// points as crosses, in the vehicle's colour).
#include <optional>
#include <string>
#include <vector>

#include "dvp/record/record.hpp"
#include "dvp/render/scene.hpp"

namespace dvp::render {

struct Style {
  int width_px = 1600;
  // With a fitted window (no view here or in the scenario), at most: a run much wider
  // than the plot's aspect gets a lower frame (fitted_height_px), not empty metres above
  // and below the road.
  int height_px = 600;
  // Road window in metres. Absent: the scenario's [view], else fit_view(run).
  std::optional<record::View> view;
  bool show_hdv_predictions = false;
  bool show_title = true;   // the scenario title in the header line
  bool show_legend = true;  // "o planned  x desired"
  double font_px = 14.0;
  // Review frames (videos, key frames; off for golden frames and figures, whose pixels
  // stay as they were): bigger marks, a desired cross only where it is more than
  // kSameMarkM (hud.hpp) from the planned point, the legend saying so, collisions in red.
  bool readable_marks = false;
  bool hud = false;  // the per-MEV band under the plot (hud.hpp)
  // Each moving vehicle's path over this many seconds up to the step, in its colour and
  // fading with age (kTrailBands bands, oldest faintest); 0 = none.
  double trail_s = 0.0;
};

// The bands a trail is drawn in: its age in trail_s / kTrailBands steps, each band one
// polyline at its own opacity.
inline constexpr int kTrailBands = 6;

// A window covering every vehicle body and trajectory point of steps [first, last]
// (all steps by default) and the whole road width, with a small margin.
record::View fit_view(const record::RunRecord& run, int first_step = 0, int last_step = -1);

// The view a frame of `run` uses under `style`: style.view, else the scenario's view,
// else fit_view(run).
record::View resolve_view(const record::RunRecord& run, const Style& style);

// The frame height at which `view` fills the plot at style.width_px in both directions
// (HUD band included), never more than style.height_px: the height of a frame whose
// window is fitted, so a long run's road fills the plot's height instead of a band of it.
int fitted_height_px(const record::RunRecord& run, const record::View& view, const Style& style);

// True when a frame of `run` under `style` has its window fitted (neither style.view nor
// the scenario's view), so its height is fitted_height_px.
bool view_is_fitted(const record::RunRecord& run, const Style& style);

// World (metres, y up) -> pixel (y down) mapping with equal scale on both axes. The
// requested view is widened along one axis so it fills `plot` exactly, centred.
struct ViewTransform {
  RectPx plot;
  double scale_px_per_m = 1.0;
  double x0_m = 0.0;  // world x at plot.x
  double y1_m = 0.0;  // world y at plot.y (top edge)
  static ViewTransform fit(const record::View& view, const RectPx& plot);
  Vec2 to_px(double x_m, double y_m) const {
    return {plot.x + (x_m - x0_m) * scale_px_per_m, plot.y + (y1_m - y_m) * scale_px_per_m};
  }
  record::View visible() const;  // the (widened) window actually shown
};

// Okabe-Ito colour-blind-safe palette, in order for MEVs M1, M2, ...
Rgba mev_colour(int mev_index);

// Where the plot area of a panel sits inside `panel`, leaving room for the header line
// (step label, legend) and the axes' tick labels.
RectPx plot_area(const RectPx& panel, const Style& style);

// Appends one panel (step `step` of `run` drawn inside `panel`, using `view`) to
// `scene`. compose() and compose_figure() both draw through this one function.
void compose_panel(Scene& scene, const record::RunRecord& run, int step, const record::View& view,
                   const RectPx& panel, const Style& style, const std::string& header);

// One full frame: the Scene has style.width_px x style.height_px. Throws InputError if
// `step` is not a step of `run`.
Scene compose(const record::RunRecord& run, int step, const Style& style = {});

// A multi-panel figure: panels stacked top to bottom at a common scale (the legend in
// the top one only), then the caption wrapped below.
struct FigurePanel {
  const record::RunRecord* run = nullptr;
  int step = 0;
  std::string header;  // e.g. "Step 2"
};

struct FigureSpec {
  std::vector<FigurePanel> panels;
  std::string caption;
  int width_px = 1200;
  // Common window for every panel; absent: fitted to all panels' steps.
  std::optional<record::View> view;
};

Scene compose_figure(const FigureSpec& figure, const Style& style = {});

// Text layout helpers shared with the backends (unhinted DejaVu Sans advances).
double text_width_px(const std::string& utf8, double size_px);
// The box a Text takes once aligned, from the font's ascender to its descender.
RectPx text_box_px(const Text& text);
std::vector<std::string> wrap_text(const std::string& utf8, double size_px, double max_width_px);

}  // namespace dvp::render
