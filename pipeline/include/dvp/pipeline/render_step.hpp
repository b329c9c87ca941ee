#pragma once
// `dvp render` as a library call: one step of a run record drawn as a figure-style
// frame and written as PNG, SVG or PDF (render/output.hpp).
#include <filesystem>
#include <string>

#include "dvp/render/frame.hpp"

namespace dvp::pipeline {

struct RenderStepOptions {
  std::filesystem::path run;     // the run record (run.json)
  std::filesystem::path output;  // .png, .svg or .pdf (render::check_output)
  int step = 0;
  render::FrameOptions frame;
  render::Backend backend = render::Backend::kCairo;
};

struct RenderStepResult {
  // Which GL provider drew it (EGL or OSMesa, the driver and its version) for the GL
  // backend, else empty.
  std::string gl_provider;
};

// Reads the run and writes the step. Throws InputError for a bad record or a step the
// run does not have, before anything is drawn.
RenderStepResult render_step(const RenderStepOptions& options);

}  // namespace dvp::pipeline
