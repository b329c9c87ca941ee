#pragma once
// One step of a run as a figure-style frame: compose(record, step, style) -> Scene,
// then a backend draws the Scene. This header is the short way for callers (golden/,
// reports/, cli/) that only want pixels.
#include <optional>

#include "dvp/render/image.hpp"
#include "dvp/sim/record.hpp"

namespace dvp::render {

enum class Backend { kCairo, kGl };

struct FrameOptions {
  int width_px = 1600;
  int height_px = 600;
  // Road window in metres; when absent the scenario's [view], else a window fitted to
  // the whole run (fixed for every step so videos do not jitter).
  std::optional<sim::View> view;
  bool show_hdv_predictions = false;
};

struct Style;
// The composer style a FrameOptions stands for (see compose.hpp).
Style style_for(const FrameOptions& options);

Image render_frame(const sim::RunRecord& run, int step, const FrameOptions& options,
                   Backend backend = Backend::kCairo);

}  // namespace dvp::render
