#pragma once
// `dvp frames` as a library call: every step of a run record as a PNG sequence
// (reports/png_sequence.hpp), drawn in the camera's shot as `dvp video` draws them.
#include <filesystem>
#include <optional>

#include "dvp/record/record.hpp"
#include "dvp/render/camera.hpp"
#include "dvp/render/frame.hpp"
#include "dvp/reports/png_sequence.hpp"

namespace dvp::pipeline {

struct FramesOptions {
  std::filesystem::path run;     // the run record (run.json)
  std::filesystem::path output;  // the folder of frame-00000.png, ...
  render::FrameOptions frame;    // size, marks, HUD and trail of every frame
  render::Backend backend = render::Backend::kCairo;
  render::CameraMode camera = render::CameraMode::kFollow;
  std::optional<record::View> window;  // the window of CameraMode::kFixed
  int zlib_level = reports::kFastPngLevel;
};

struct FramesResult {
  std::filesystem::path folder;
  int frames = 0;
  int width_px = 0;       // of the camera's shot
  int height_px = 0;      // of the camera's shot
  int stale_removed = 0;  // frames of an earlier, longer sequence removed from the folder
};

// Reads the run and writes one frame per step. Throws InputError for a bad record or an
// unusable folder; a sequence that fails part-way leaves the folder as it was.
FramesResult write_frames(const FramesOptions& options);

}  // namespace dvp::pipeline
