// dvp video RUN.json -o run.mp4|run.webm [--fps N] [--crf N] [--preset P] [--backend cairo|gl]
//           [--size WxH] [--camera follow|fit|fixed] [--view x0,x1,y0,y1] [--verbose]
// Review frames: readable marks and the per-MEV HUD (render/hud.hpp), in the camera's
// window (render/camera.hpp; follow chooses the frame height). Every step of the run is
// one frame, drawn a frame or two ahead on a thread of its own and pushed straight to
// the encoder (pipeline/run_video.hpp; no PNGs in between). .mp4 is H.264 (libx264),
// .webm is VP9. Bad input or an unwritable path: one line, exit 2, no file left behind.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/pipeline/run_video.hpp"
#include "dvp/reports/video_writer.hpp"
#include "frame_args.hpp"
#include "option_checks.hpp"

namespace dvp::cli {

namespace {

struct Args {
  std::string run, output, backend = "cairo", size = "1280x480", preset = "medium",
                           camera = "follow", view;
  int fps = 25;
  int crf = 18;
  int threads = 0;
  bool verbose = false;
  double trail_s = 0.0;
};

void add_video_options(CLI::App& cmd, Args& args) {
  cmd.add_option("run", args.run, "Run record (run.json)")->required();
  cmd.add_option("-o,--output", args.output, "Video to write: .mp4 (H.264) or .webm (VP9)")
      ->required();
  cmd.add_option("--fps", args.fps, "Frames per second (25 = real time at 40 ms steps)")
      ->check(whole_number(1, 1000))
      ->capture_default_str();
  cmd.add_option("--crf", args.crf,
                 "Constant rate factor (lower is better: 0..51 H.264, 0..63 VP9)")
      ->check(whole_number(0, 63))
      ->capture_default_str();
  cmd.add_option("--preset", args.preset, "x264 preset (ultrafast .. veryslow)")
      ->capture_default_str();
  cmd.add_option("--backend", args.backend, "cairo or gl (Mesa llvmpipe through EGL or OSMesa)")
      ->capture_default_str();
  cmd.add_option("--size", args.size,
                 "Frame WIDTHxHEIGHT in pixels (odd sizes are padded; --camera follow keeps the "
                 "width only)")
      ->capture_default_str();
  add_camera_options(cmd, args.camera, args.view);
  add_trail_option(cmd, args.trail_s);
  cmd.add_option("--threads", args.threads,
                 "Encoder threads, 0 = 1.5 per core as x264 chooses (the bytes depend on the "
                 "count, not on the run)")
      ->check(whole_number(0, reports::kMaxEncoderThreads))
      ->capture_default_str();
  cmd.add_flag("--verbose", args.verbose, "Show the encoder's (libav*, libx264) own log on stderr");
}

// The codec -o names: .mp4 or .webm. A device or FIFO (`-o /dev/null`) has no extension
// to go by: it gets the MP4.
reports::VideoCodec video_codec_for(const std::string& output) {
  const std::string ext = std::filesystem::path(output).extension().string();
  std::error_code ec;
  const auto st = std::filesystem::status(output, ec);
  const bool device = std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) &&
                      !std::filesystem::is_directory(st);
  if (ext == ".mp4" || (device && ext != ".webm")) return reports::VideoCodec::kH264;
  if (ext == ".webm") return reports::VideoCodec::kVp9;
  throw InputError(output,
                   "unknown video format (expected a .mp4 or .webm file name, or a device such "
                   "as /dev/null)");
}

void write_video(const Args& args) {
  reports::set_libav_logging(args.verbose);
  pipeline::RunVideoFileOptions options;
  options.run = args.run;
  options.output = args.output;
  reports::VideoOptions& video = options.video;
  video.codec = video_codec_for(args.output);
  video.fps = args.fps;
  video.crf = args.crf;
  video.preset = args.preset;
  video.threads = args.threads;
  reports::validate(video);
  parse_frame_size(args.size, options.frame.width_px, options.frame.height_px);
  options.backend = parse_frame_backend(args.backend);
  options.camera = parse_frame_camera(args.camera);
  options.window = camera_window(options.camera, args.view);
  options.frame.readable_marks = true;
  options.frame.hud = true;
  options.frame.trail_s = args.trail_s;
  const pipeline::RunVideo written = pipeline::write_run_video_file(options);
  fmt::print("{}: {} frames, {}x{}, {:.2f} s at {} fps ({})\n", escape_control(args.output),
             written.frames, written.width, written.height,
             static_cast<double>(written.frames) / video.fps, video.fps,
             reports::encoder_name(video.codec));
}

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp video run.json -o run.mp4",
                     "dvp video run.json --camera fit --preset veryfast -o run.webm",
                     "dvp video run.json --trail 2 -o trail.mp4"});
  auto args = std::make_shared<Args>();
  add_video_options(*cmd, *args);
  cmd->callback([args] { write_video(*args); });
}

}  // namespace

const Command kVideoCommand{
    "video", "Encode every step of a run as a video (H.264 .mp4 or VP9 .webm)", add_options};

}  // namespace dvp::cli
