#include "dvp/render/frame.hpp"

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
  return style;
}

Image render_frame(const sim::RunRecord& run, int step, const FrameOptions& options,
                   Backend backend) {
  const Scene scene = compose(run, step, style_for(options));
  return backend == Backend::kGl ? draw_gl(scene) : draw_cairo(scene);
}

}  // namespace dvp::render
