#pragma once
// Review videos: frames pushed one at a time from memory into libavcodec,
// muxed by libavformat. Memory stays bounded however long the run (the encoder holds at
// most its look-ahead window). The file is written under a temporary name in the target
// folder and renamed over the target by close(); if anything fails, or the writer is
// destroyed without close(), the temporary file is removed and nothing is left behind.
//
// The codec libraries live in a plugin beside dvp (libdvp_video.so), opened on the first
// video; a missing plugin is an InputError naming it.
//
// Threads and determinism: x264 runs frame threads (each thread encodes a whole frame,
// staggered one motion-search band behind the frame it references) and lets the caller
// go on meanwhile, until all of them are busy: push() then waits, which is why the
// callers draw their frames ahead on another thread (draw_ahead.hpp). push() itself
// belongs to one thread at a time. x264 is deterministic for a fixed number of
// threads (its --non-deterministic switch is off): the thread count changes the bytes
// (each thread's reference rows and the rate control's delayed feedback depend on it),
// the run does not. Sliced threads would cut each frame into one slice per thread,
// again fixed by the count, at a higher bit rate for the same quality and less speed.
// So identical frames with the same VideoOptions::threads (and build) give
// byte-identical files; the default, 1.5 threads per core, gives the same bytes on any
// machine with that many cores. VP9 (libvpx) encodes tile columns on the threads, also
// fixed by the count. The muxer writes no creation time.
// A video encoded after others in one process (as `dvp report` does) has the same bytes
// too: x264's AVX-512 code reads bytes of its own buffers that it never wrote, so what
// earlier videos left on the heap changed a later one, and on a CPU with AVX-512 x264 is
// held to AVX2 (video_encoder.cpp; VideoWriter.EarlierVideosInTheProcessDoNotChangeTheBytes
// fails without it there, the speed of `dvp video` is the same).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dvp/image/image.hpp"

namespace dvp::reports {

enum class VideoCodec {
  kH264,  // libx264, yuv420p, MP4 with +faststart (the review format)
  kVp9,   // libvpx-vp9, yuv420p, WebM (second <source> for browsers without H.264)
};

struct VideoOptions {
  VideoCodec codec = VideoCodec::kH264;
  int fps = 25;  // 25 fps = real time at the paper's 40 ms steps
  // Constant rate factor: 0 (lossless) .. 51 for H.264, 0 .. 63 for VP9. Lower is better.
  int crf = 18;
  // x264 preset (speed/size trade-off); ignored for VP9.
  std::string preset = "medium";
  // Encoder threads; 0 is x264's automatic count, 1.5 per core (at most
  // kMaxEncoderThreads). The bytes of a video depend on this count (see above).
  int threads = 0;
};

inline constexpr int kMaxEncoderThreads = 16;
// The thread count `options` asks for, 0 resolved to 1.5 per core.
int encoder_threads(const VideoOptions& options);

// Throws InputError for bad options (fps <= 0, crf out of range, a preset x264 does not
// have).
void validate(const VideoOptions& options);
// The presets libx264 accepts, fastest first ("ultrafast" .. "placebo").
const std::vector<std::string>& x264_presets();

// libav* and libx264 print nothing by default (an encoder failure is one InputError
// line that quotes their last error); verbose restores their log on stderr. Process-wide.
void set_libav_logging(bool verbose);

class VideoWriter {
 public:
  // Opens the encoder for frames of width x height. Odd sizes are padded to the next
  // even size by repeating the last column/row (yuv420p needs even sizes).
  // Throws InputError (one line naming `file`) if the encoder is missing from this
  // libavcodec build, the folder does not exist or is not writable, or a size is <= 0.
  VideoWriter(const std::filesystem::path& file, int width, int height,
              const VideoOptions& options = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  VideoWriter(VideoWriter&&) noexcept;
  VideoWriter& operator=(VideoWriter&&) noexcept;

  // Encodes one frame; it must have the size given at construction. Alpha is ignored
  // (frames are opaque renders).
  void push(const image::Image& frame);
  // Flushes the encoder, writes the trailer (moving the index to the front for MP4) and
  // renames the temporary file to the target. Throws InputError if no frame was pushed.
  void close();

  int frames_pushed() const;
  int encoded_width() const;   // even
  int encoded_height() const;  // even

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The encoder name ("libx264", "libvpx-vp9").
const char* encoder_name(VideoCodec codec);
// True if this libavcodec build has the encoder.
bool encoder_available(VideoCodec codec);
// "libavcodec 59.37.100, libavformat 59.27.100, ..." for the report's totals.
std::string libav_versions();

}  // namespace dvp::reports
