// write_frames: run.json -> camera shot -> one PNG per step.
#include "dvp/pipeline/frames.hpp"

namespace dvp::pipeline {

FramesResult write_frames(const FramesOptions& options) {
  const record::RunRecord run = record::read_run(options.run);
  const render::CameraShot shot =
      render::camera_shot(run, options.camera, options.frame, options.window);
  reports::PngSequenceWriter writer(options.output, options.zlib_level);
  for (std::size_t s = 0; s < run.steps.size(); ++s) {
    writer.push(render::render_frame(run, static_cast<int>(s),
                                     render::frame_at(options.frame, shot, s), options.backend));
  }
  FramesResult result;
  result.stale_removed = writer.finish();
  result.folder = writer.folder();
  result.frames = writer.frames_written();
  result.width_px = shot.width_px;
  result.height_px = shot.height_px;
  return result;
}

}  // namespace dvp::pipeline
