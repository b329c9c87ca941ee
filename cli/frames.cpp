// dvp frames RUN.json -o DIR [--backend cairo|gl] [--size WxH] [--level 0..9]
//            [--camera follow|fit|fixed] [--view x0,x1,y0,y1] [--hud]
// Every step of the run as DIR/frame-00000.png, ... (fast zlib level by default), as
// `dvp video` draws them (readable marks, the camera's window), the HUD on request.
#include "dvp/pipeline/frames.hpp"

#include <fmt/format.h>

#include <memory>
#include <string>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "frame_args.hpp"
#include "option_checks.hpp"

namespace dvp::cli {

namespace {

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp frames run.json --hud -o frames"});
  struct Args {
    std::string run, output, backend = "cairo", size = "1280x480", camera = "follow", view;
    int level = reports::kFastPngLevel;
    bool hud = false;
    double trail_s = 0.0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("run", args->run, "Run record (run.json)")->required();
  cmd->add_option("-o,--output", args->output,
                  "Folder to write the frames into (created if missing)")
      ->required();
  cmd->add_option("--backend", args->backend, "cairo or gl (Mesa llvmpipe through EGL or OSMesa)")
      ->capture_default_str();
  cmd->add_option("--size", args->size,
                  "Frame WIDTHxHEIGHT in pixels (--camera follow keeps the width only)")
      ->capture_default_str();
  add_camera_options(*cmd, args->camera, args->view);
  add_trail_option(*cmd, args->trail_s);
  cmd->add_flag("--hud", args->hud,
                "Draw the per-MEV band (speed, acceleration, K, plan = desire) as videos do");
  cmd->add_option("--level", args->level, "zlib level 0..9 (1 is fast)")
      ->check(whole_number(0, 9))
      ->capture_default_str();
  cmd->callback([args] {
    pipeline::FramesOptions options;
    options.run = args->run;
    options.output = args->output;
    parse_frame_size(args->size, options.frame.width_px, options.frame.height_px);
    options.backend = parse_frame_backend(args->backend);
    if (args->level < 0 || args->level > 9) {
      throw InputError("--level", fmt::format("expected a zlib level 0..9, got {}", args->level));
    }
    options.camera = parse_frame_camera(args->camera);
    options.window = camera_window(options.camera, args->view);
    options.frame.readable_marks = true;
    options.frame.hud = args->hud;
    options.frame.trail_s = args->trail_s;
    options.zlib_level = args->level;
    const pipeline::FramesResult frames = pipeline::write_frames(options);
    const int stale = frames.stale_removed;
    fmt::print("{}: {} frames ({}x{}){}\n", escape_control(frames.folder.string()), frames.frames,
               frames.width_px, frames.height_px,
               stale > 0 ? fmt::format(", removed {} stale frame{} of a longer run", stale,
                                       stale == 1 ? "" : "s")
                         : std::string());
  });
}

}  // namespace

const Command kFramesCommand{
    "frames", "Write every step of a run as a PNG sequence (frame-00000.png, ...)", add_options};

}  // namespace dvp::cli
