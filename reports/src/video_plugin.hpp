#pragma once
// The entry point of libdvp_video.so, the plugin that holds the whole codec stack
// (libavcodec with x264 and libvpx, libavformat, libavutil): opened by VideoWriter on
// the first video (video_writer.cpp), so no other command loads it. The plugin only
// encodes into the file it is given; the temporary name, the rename into place and the
// clean-up on a signal stay in dvp (dvp/base/atomic_file.hpp), whose registry of
// temporary files the signal handler reads. Plugin and executable come from one build,
// so C++ types (and InputError) cross the boundary; the ABI number catches a plugin left
// from another build.
#include <memory>
#include <string>

#include "dvp/image/image.hpp"
#include "dvp/reports/video_writer.hpp"

namespace dvp::reports {

// 2: Image pixels on PixelAllocator (frames cross the boundary by reference).
inline constexpr int kVideoPluginAbi = 2;

class VideoEncoder {
 public:
  virtual ~VideoEncoder() = default;
  // One frame of the size given to open (odd sizes are padded by the encoder).
  virtual void push(const image::Image& frame) = 0;
  // Flushes the encoder and writes the trailer; the file is complete when it returns.
  virtual void finish() = 0;
};

struct VideoPlugin {
  int abi = kVideoPluginAbi;
  // Encodes into `file` (created), frames of width x height. Errors are InputError
  // naming `target` (the name the user gave).
  std::unique_ptr<VideoEncoder> (*open)(const std::string& file, const std::string& target,
                                        int width, int height,
                                        const VideoOptions& options) = nullptr;
  bool (*encoder_available)(VideoCodec codec) = nullptr;
  std::string (*versions)() = nullptr;
  void (*set_logging)(bool verbose) = nullptr;
};

}  // namespace dvp::reports

extern "C" const dvp::reports::VideoPlugin* dvp_video_plugin();
