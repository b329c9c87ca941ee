#include "dvp/render/frame.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "dvp/base/error.hpp"
#include "dvp/render/cairo_backend.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/gl_backend.hpp"

namespace dvp::render {

Style style_for(const FrameOptions& options) {
  Style style;
  style.width_px = options.width_px;
  style.height_px = options.height_px;
  style.view = options.view;
  style.show_hdv_predictions = options.show_hdv_predictions;
  style.readable_marks = options.readable_marks;
  style.hud = options.hud;
  style.trail_s = options.trail_s;
  style.show_title = options.show_title;
  return style;
}

namespace {
image::Image draw(const Scene& scene, Backend backend) {
  return backend == Backend::kGl ? draw_gl(scene) : draw_cairo(scene);
}
int even(int v) { return std::max(2, v + (v & 1)); }
}  // namespace

std::optional<Backend> backend_named(std::string_view name) {
  if (name == "cairo") return Backend::kCairo;
  if (name == "gl") return Backend::kGl;
  return std::nullopt;
}

void check_frame_size(int w, int h, const std::string& where) {
  if (w < 1 || h < 1)
    throw InputError(where,
                     fmt::format("{}x{} is not a frame size (each side at least 1 pixel)", w, h));
  if (w > kMaxFrameSidePx || h > kMaxFrameSidePx ||
      static_cast<std::int64_t>(w) * h > kMaxFramePixels) {
    throw InputError(
        where, fmt::format("{}x{} is too large (at most {} pixels a side and {} in all)", w, h,
                           kMaxFrameSidePx, kMaxFramePixels));
  }
}

image::Image render_frame(const record::RunRecord& run, int step, const FrameOptions& options,
                          Backend backend) {
  return draw(compose(run, step, style_for(options)), backend);
}

FrameOptions with_fixed_view(const record::RunRecord& run, FrameOptions options) {
  if (options.view || run.steps.empty()) return options;
  const Style style = style_for(options);
  options.view = resolve_view(run, style);
  // The height compose() would give the fitted window, kept now that the view is fixed.
  if (view_is_fitted(run, style)) options.height_px = fitted_height_px(run, *options.view, style);
  return options;
}

image::Image render_thumbnail(const record::RunRecord& run, int step, const FrameOptions& frame,
                              int width_px, Backend backend) {
  FrameOptions thumb = frame;
  thumb.width_px = even(width_px);
  thumb.height_px = even(width_px * frame.height_px / std::max(1, frame.width_px));
  Style style = style_for(thumb);
  style.show_title = false;
  style.show_legend = false;
  style.font_px = 9.0;
  return draw(compose(run, step, style), backend);
}

}  // namespace dvp::render
