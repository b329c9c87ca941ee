#pragma once
// The camera of videos and key frames: a pure function of the run record and the
// frame size giving the road window of every step.
//   fit     the whole run in one window (every step the same);
//   fixed   a window the caller gives (--view);
//   follow  a window of constant scale (no zoom pumping) whose centre follows the MEVs
//           and the vehicles they interact with, smoothed over the whole run forwards
//           and backwards (no lag, no jumps), with a frame height chosen so the road
//           fills the plot's height.
#include <optional>
#include <string_view>
#include <vector>

#include "dvp/record/record.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/frame.hpp"

namespace dvp::render {

enum class CameraMode : std::uint8_t { kFollow, kFit, kFixed };

// "follow", "fit" or "fixed"; nothing for any other name.
std::optional<CameraMode> camera_named(std::string_view name);

struct CameraShot {
  int width_px = 0;  // the frame every view was made for
  int height_px = 0;
  double scale_px_per_m = 0.0;      // follow: the one scale of the whole run
  std::vector<record::View> views;  // one per entry of run.steps
};

// The shortest MEV drawn at least this long, in pixels per 1280 pixels of frame width.
inline constexpr double kFollowMinVehiclePx = 64.0;

// `style` gives the frame width, the fonts (so the plot area is known) and whether a
// HUD band is drawn; for fit and fixed also the height, which follow chooses itself
// (even, so a video needs no padding). kFixed needs `fixed` (throws InputError naming
// --view otherwise). A run without steps gives no views.
CameraShot camera_shot(const record::RunRecord& run, CameraMode mode, const Style& style,
                       const std::optional<record::View>& fixed = std::nullopt);

// `options` for the step at index `k` of the run: the shot's frame size and window.
inline FrameOptions frame_at(FrameOptions options, const CameraShot& shot, std::size_t k) {
  options.width_px = shot.width_px;
  options.height_px = shot.height_px;
  if (k < shot.views.size()) options.view = shot.views[k];
  return options;
}

// The shot for `options` (its width, height, HUD and marks), as camera_shot.
CameraShot camera_shot(const record::RunRecord& run, CameraMode mode, const FrameOptions& options,
                       const std::optional<record::View>& fixed = std::nullopt);

}  // namespace dvp::render
