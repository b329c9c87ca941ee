// VideoOptions checks and names: no codec library needed (the report validates its
// options before anything is drawn, without loading the video plugin).
#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "dvp/base/error.hpp"
#include "dvp/reports/video_writer.hpp"

namespace dvp::reports {

const char* encoder_name(VideoCodec codec) {
  return codec == VideoCodec::kH264 ? "libx264" : "libvpx-vp9";
}

const std::vector<std::string>& x264_presets() {
  // x264_preset_names (x264.h), fastest first.
  static const std::vector<std::string> names{"ultrafast", "superfast", "veryfast", "faster",
                                              "fast",      "medium",    "slow",     "slower",
                                              "veryslow",  "placebo"};
  return names;
}

void validate(const VideoOptions& options) {
  if (options.fps <= 0 || options.fps > 1000) {
    throw InputError("--fps", fmt::format("expected a frame rate in 1..1000, got {}", options.fps));
  }
  const int max_crf = options.codec == VideoCodec::kH264 ? 51 : 63;
  if (options.crf < 0 || options.crf > max_crf) {
    throw InputError("--crf", fmt::format("expected 0..{} for {}, got {}", max_crf,
                                          encoder_name(options.codec), options.crf));
  }
  // Checked for VP9 too: the report encodes both from the same options.
  const auto& presets = x264_presets();
  if (std::find(presets.begin(), presets.end(), options.preset) == presets.end()) {
    throw InputError("--preset", fmt::format("unknown x264 preset '{}' (expected {})",
                                             options.preset, fmt::join(presets, ", ")));
  }
  if (options.threads < 0 || options.threads > kMaxEncoderThreads) {
    throw InputError("--threads", fmt::format("expected 0 (1.5 per core) .. {}, got {}",
                                              kMaxEncoderThreads, options.threads));
  }
}

int encoder_threads(const VideoOptions& options) {
  if (options.threads > 0) return options.threads;
  // x264's own automatic count (and so ffmpeg's default): 1.5 per core. One more frame
  // in flight than cores keeps the cores busy while frames wait for their references;
  // with the frames drawn ahead (draw_ahead.hpp), 4 threads are no faster than 3 on 2
  // cores and 2 are slower (docs/benchmarks.md#figures-the-code-relies-on).
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::clamp(cores + cores / 2, 1, kMaxEncoderThreads);
}

}  // namespace dvp::reports
