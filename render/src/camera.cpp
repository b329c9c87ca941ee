// The follow camera: what matters at each step is an x interval (MEV bodies and the
// vehicles near them); one scale fits the widest such interval of the run (at least
// the minimum vehicle size), and the window's centre is that interval's midpoint,
// smoothed forwards then backwards (zero lag) and then clamped so the interval stays
// inside. Every operation is a convex combination or a clamp of quantities that move
// at most one vehicle displacement per step, so the window never moves faster.
#include "dvp/render/camera.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "dvp/base/error.hpp"
#include "dvp/render/hud.hpp"

namespace dvp::render {
namespace {

// An HDV within this x distance of an MEV is "what it interacts with" (a little more
// than a prediction horizon at urban speed would be the whole road; this is what the
// planners of Fig. 1-5 react to first).
constexpr double kInteractionM = 12.0;
constexpr double kMarginM = 2.0;      // beyond the outermost body
constexpr double kMinWindowM = 45.0;  // close vehicles are not drawn road-height tall
constexpr double kSmoothingS = 0.8;   // time constant of the centre's smoothing
constexpr double kRoadMarginM = 0.6;  // above and below the road (as fit_view)

struct Interval {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double a, double b) {
    lo = std::min(lo, a);
    hi = std::max(hi, b);
  }
  bool empty() const { return !(lo <= hi); }
};

double half_extent_x(const record::VehicleRecord& v) {
  return 0.5 * (std::abs(std::cos(v.state.heading)) * v.spec.length_m +
                std::abs(std::sin(v.state.heading)) * v.spec.width_m);
}

// The x interval that matters at one step: every MEV body, and every other vehicle
// within kInteractionM of one; without MEVs, every vehicle.
Interval interest(const record::StepRecord& step) {
  Interval mevs;
  for (const auto& v : step.vehicles) {
    if (v.spec.kind == record::VehicleKind::kMev)
      mevs.add(v.state.x - half_extent_x(v), v.state.x + half_extent_x(v));
  }
  Interval out = mevs;
  for (const auto& v : step.vehicles) {
    const double h = half_extent_x(v);
    if (mevs.empty() ||
        (v.state.x + h >= mevs.lo - kInteractionM && v.state.x - h <= mevs.hi + kInteractionM)) {
      out.add(v.state.x - h, v.state.x + h);
    }
  }
  return out;
}

double min_mev_length(const record::RunRecord& run) {
  double out = std::numeric_limits<double>::infinity();
  for (const auto& v : run.steps.front().vehicles) {
    if (v.spec.kind == record::VehicleKind::kMev) out = std::min(out, v.spec.length_m);
  }
  if (!std::isfinite(out)) {
    for (const auto& v : run.steps.front().vehicles) out = std::min(out, v.spec.length_m);
  }
  return std::isfinite(out) ? out : 4.0;
}

// Pixels of the frame outside the plot (header and axis labels), and of the HUD band.
double chrome_height_px(const record::RunRecord& run, const Style& style) {
  constexpr double kProbe = 1000.0;
  const RectPx plot = plot_area({0.0, 0.0, static_cast<double>(style.width_px), kProbe}, style);
  return kProbe - plot.h + hud_height_px(run, style);
}

CameraShot follow(const record::RunRecord& run, const Style& style) {
  CameraShot shot;
  shot.width_px = style.width_px;
  const double plot_w = plot_area({0.0, 0.0, static_cast<double>(style.width_px), 1000.0}, style).w;
  std::vector<Interval> want;
  double widest = kMinWindowM;
  for (const auto& s : run.steps) {
    Interval i = interest(s);
    if (i.empty()) i.add(0.0, 0.0);
    i.lo -= kMarginM;
    i.hi += kMarginM;
    widest = std::max(widest, i.hi - i.lo);
    want.push_back(i);
  }
  const double min_scale = kFollowMinVehiclePx * style.width_px / 1280.0 / min_mev_length(run);
  shot.scale_px_per_m = std::max(plot_w / widest, min_scale);
  const double window_m = plot_w / shot.scale_px_per_m;

  // Centre: midpoints, smoothed forwards and backwards (first-order, zero phase).
  const double dt = run.scenario.dt_s > 0.0 ? run.scenario.dt_s : 0.04;
  const double a = 1.0 - std::exp(-dt / kSmoothingS);
  std::vector<double> c;
  for (const auto& i : want) c.push_back(0.5 * (i.lo + i.hi));
  for (std::size_t k = 1; k < c.size(); ++k) c[k] = c[k - 1] + a * (c[k] - c[k - 1]);
  for (std::size_t k = c.size(); k-- > 1;) c[k - 1] = c[k] + a * (c[k - 1] - c[k]);

  const double y0 = run.scenario.road.y_min_m() - kRoadMarginM,
               y1 = run.scenario.road.y_max_m() + kRoadMarginM;
  const double plot_h = std::ceil((y1 - y0) * shot.scale_px_per_m);
  const int h = static_cast<int>(plot_h + chrome_height_px(run, style));
  shot.height_px = std::max(2, h + (h & 1));
  for (std::size_t k = 0; k < c.size(); ++k) {
    // Keep the interval inside when it fits; else its front (where the road ahead is).
    const double lo = want[k].hi - window_m / 2.0, hi = want[k].lo + window_m / 2.0;
    const double centre = lo <= hi ? std::clamp(c[k], lo, hi) : lo;
    shot.views.push_back({centre - window_m / 2.0, centre + window_m / 2.0, y0, y1});
  }
  return shot;
}

}  // namespace

std::optional<CameraMode> camera_named(std::string_view name) {
  if (name == "follow") return CameraMode::kFollow;
  if (name == "fit") return CameraMode::kFit;
  if (name == "fixed") return CameraMode::kFixed;
  return std::nullopt;
}

CameraShot camera_shot(const record::RunRecord& run, CameraMode mode, const Style& style,
                       const std::optional<record::View>& fixed) {
  if (mode == CameraMode::kFixed && !fixed)
    throw InputError("--view", "--camera fixed needs a window x0,x1,y0,y1");
  if (style.width_px <= 0 || style.height_px <= 0) {
    throw InputError("size",
                     fmt::format("{}x{} is not a positive size", style.width_px, style.height_px));
  }
  if (run.steps.empty()) return {style.width_px, style.height_px, 0.0, {}};
  if (mode == CameraMode::kFollow) {
    // The follow camera's height comes from the road: a tall one at a small vehicle's
    // scale can ask for more than any frame may be, refused here before a pixel is drawn.
    CameraShot shot = follow(run, style);
    const std::int64_t w = shot.width_px, h = shot.height_px;
    if (h > kMaxFrameSidePx || w * h > kMaxFramePixels) {
      throw InputError(
          run.scenario.name,
          fmt::format(
              "the follow camera's frame for this road would be {}x{} pixels, above the limit "
              "({} a side, {} in all); give a smaller --size or --camera fit",
              w, h, kMaxFrameSidePx, kMaxFramePixels));
    }
    return shot;
  }
  CameraShot shot{style.width_px, style.height_px, 0.0, {}};
  Style s = style;
  if (mode == CameraMode::kFixed) s.view = fixed;
  const record::View view = resolve_view(run, s);
  shot.views.assign(run.steps.size(), view);
  // A fitted window keeps the whole run's x extent and gets a frame no higher than it
  // needs, so the road fills the plot's height; a window given is kept at the size given.
  if (view_is_fitted(run, s)) shot.height_px = fitted_height_px(run, view, s);
  const double panel_h = static_cast<double>(shot.height_px) - hud_height_px(run, style);
  const RectPx plot = plot_area({0.0, 0.0, static_cast<double>(style.width_px), panel_h}, style);
  shot.scale_px_per_m = ViewTransform::fit(view, plot).scale_px_per_m;
  return shot;
}

CameraShot camera_shot(const record::RunRecord& run, CameraMode mode, const FrameOptions& options,
                       const std::optional<record::View>& fixed) {
  FrameOptions o = options;
  if (mode == CameraMode::kFit) o.view.reset();  // the scenario's [view], else the whole run
  return camera_shot(run, mode, style_for(o), fixed);
}

}  // namespace dvp::render
