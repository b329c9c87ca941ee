// render_step: run.json -> the step's scene -> PNG, SVG or PDF.
#include "dvp/pipeline/render_step.hpp"

#include <fmt/format.h>

#include "dvp/base/error.hpp"
#include "dvp/record/record.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/gl_backend.hpp"
#include "dvp/render/output.hpp"

namespace dvp::pipeline {

RenderStepResult render_step(const RenderStepOptions& options) {
  const record::RunRecord run = record::read_run(options.run);
  if (run.steps.empty() || options.step < 0 || options.step > run.steps.back().step) {
    throw InputError(options.run.string(),
                     fmt::format("--step {} is out of range (the run has steps 0..{})",
                                 options.step, run.steps.empty() ? -1 : run.steps.back().step));
  }
  const render::Scene scene = render::compose(run, options.step, render::style_for(options.frame));
  render::write_scene(scene, options.output, options.backend);
  RenderStepResult result;
  // A GL frame differs with the driver, so the caller can say what made this one.
  if (options.backend == render::Backend::kGl)
    result.gl_provider = render::gl_provider_description();
  return result;
}

}  // namespace dvp::pipeline
