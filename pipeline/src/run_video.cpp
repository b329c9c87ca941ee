// write_run_video and write_run_video_file (run_video.hpp).
#include "dvp/pipeline/run_video.hpp"

#include <chrono>
#include <optional>

#include "dvp/base/error.hpp"

namespace dvp::pipeline {

RunVideo write_run_video(const record::RunRecord& run, const render::FrameOptions& frame,
                         const render::CameraShot& shot, render::Backend backend,
                         const std::filesystem::path& file, const reports::VideoOptions& options,
                         int ahead) {
  std::optional<reports::VideoWriter> writer;
  RunVideo out;
  out.times = reports::draw_ahead(
      static_cast<int>(run.steps.size()),
      [&](int s) {
        return render::render_frame(
            run, s, render::frame_at(frame, shot, static_cast<std::size_t>(s)), backend);
      },
      [&](int, const image::Image& image) {
        // Opened on the first frame, with its size (odd sizes are the writer's to pad).
        if (!writer) writer.emplace(file, image.width, image.height, options);
        writer->push(image);
      },
      ahead);
  if (!writer) return out;
  const auto t0 = std::chrono::steady_clock::now();
  writer->close();
  out.times.consume_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.frames = writer->frames_pushed();
  out.width = writer->encoded_width();
  out.height = writer->encoded_height();
  return out;
}

RunVideo write_run_video_file(const RunVideoFileOptions& options) {
  const record::RunRecord run = record::read_run(options.run);
  if (run.steps.empty()) throw InputError(options.run.string(), "the run has no steps");
  const render::CameraShot shot =
      render::camera_shot(run, options.camera, options.frame, options.window);
  return write_run_video(run, options.frame, shot, options.backend, options.output, options.video);
}

}  // namespace dvp::pipeline
