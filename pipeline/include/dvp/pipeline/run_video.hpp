#pragma once
// A run as a review video: every step drawn in the camera's shot (render/camera.hpp)
// and encoded, the drawing a frame or two ahead of the encoder (reports/draw_ahead.hpp).
// `dvp video`, the report's non-cooperative video and the video benchmark
// (bench/report_video.cpp) all encode through here.
#include <filesystem>
#include <optional>

#include "dvp/record/record.hpp"
#include "dvp/render/camera.hpp"
#include "dvp/render/frame.hpp"
#include "dvp/reports/draw_ahead.hpp"
#include "dvp/reports/video_writer.hpp"

namespace dvp::pipeline {

struct RunVideo {
  int frames = 0;
  int width = 0;   // encoded (even)
  int height = 0;  // encoded (even)
  // Drawing and encoding overlap: their sum is more than the wall time. consume_s is
  // the encoding, the encoder's flush at the end included.
  reports::DrawAheadTimes times;
};

// Writes `file` (through reports::VideoWriter: a temporary name, renamed when complete)
// from every step of `run`, drawn with `frame` in `shot`. A run without steps writes
// nothing and returns 0 frames. Errors of drawing or encoding are rethrown as thrown,
// with no file left behind.
RunVideo write_run_video(const record::RunRecord& run, const render::FrameOptions& frame,
                         const render::CameraShot& shot, render::Backend backend,
                         const std::filesystem::path& file, const reports::VideoOptions& options,
                         int ahead = reports::kFramesAhead);

// `dvp video` as a library call: the run record `run` read and written as a video in
// the camera's shot.
struct RunVideoFileOptions {
  std::filesystem::path run;     // the run record (run.json)
  std::filesystem::path output;  // the video (or a device such as /dev/null)
  render::FrameOptions frame;    // size, marks, HUD and trail of every frame
  render::Backend backend = render::Backend::kCairo;
  render::CameraMode camera = render::CameraMode::kFollow;
  std::optional<record::View> window;  // the window of CameraMode::kFixed
  reports::VideoOptions video;
};

// Throws InputError for a bad record or one without steps, before anything is written;
// otherwise as write_run_video.
RunVideo write_run_video_file(const RunVideoFileOptions& options);

}  // namespace dvp::pipeline
