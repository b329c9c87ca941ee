#pragma once
// One step of a run as a figure-style frame: compose(record, step, style) -> Scene,
// then a backend draws the Scene. This header is the short way for callers (golden/,
// reports/, cli/) that only want pixels.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "dvp/image/image.hpp"
#include "dvp/record/record.hpp"

namespace dvp::render {

enum class Backend { kCairo, kGl };

// "cairo" or "gl"; nothing for any other name (callers say where the name came from).
std::optional<Backend> backend_named(std::string_view name);

// The largest frame dvpsim draws, writes or encodes: each side at most 8192 pixels and
// at most 2^25 pixels in all (8192x4096; 8K UHD, 7680x4320, fits). Cairo could draw up to
// 32767 a side, but OSMesa's 4x multisampled framebuffer of 16384x16384 is incomplete,
// and memory grows with the area: a GL frame of 8192x8192 takes gigabytes, and libx264
// (preset medium) several times that for its look-ahead frames
// (docs/benchmarks.md#figures-the-code-relies-on). Every --size (cli/frame_args.cpp) and
// the Python module's size go through check_frame_size.
inline constexpr int kMaxFrameSidePx = 8192;
inline constexpr std::int64_t kMaxFramePixels = std::int64_t{1} << 25;

// Throws InputError naming `where` (the option) unless both sides are at least 1 and the
// frame is within the limits above.
void check_frame_size(int width_px, int height_px, const std::string& where);

struct FrameOptions {
  int width_px = 1600;
  int height_px = 600;
  // Road window in metres; when absent the scenario's [view], else a window fitted to
  // the whole run (fixed for every step so videos do not jitter).
  std::optional<record::View> view;
  bool show_hdv_predictions = false;
  bool readable_marks = false;  // Style::readable_marks
  bool hud = false;             // Style::hud
  double trail_s = 0.0;         // Style::trail_s
  bool show_title = true;       // Style::show_title
};

struct Style;
// The composer style a FrameOptions stands for (see compose.hpp).
Style style_for(const FrameOptions& options);

image::Image render_frame(const record::RunRecord& run, int step, const FrameOptions& options,
                          Backend backend = Backend::kCairo);

// `options` with the road window resolved once for the whole run (the scenario's view,
// else fitted to every step), so drawing every step does not refit the window each
// time. The pixels are the same as with `options`.
FrameOptions with_fixed_view(const record::RunRecord& run, FrameOptions options);

// A small picture of `step` in the window of `frame` (with_fixed_view), `width_px` wide
// at the frame's aspect: no title or legend line (they would not be legible), smaller
// tick labels. The report's thumbnails.
image::Image render_thumbnail(const record::RunRecord& run, int step, const FrameOptions& frame,
                              int width_px, Backend backend = Backend::kCairo);

}  // namespace dvp::render
