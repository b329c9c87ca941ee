// dvp render RUN.json --step N [--backend cairo|gl] [--size WxH] [--view x0,x1,y0,y1]
//            [--hdv-predictions] -o OUT.{png,svg,pdf}
// Every argument is checked before the run is read, and the run before anything is
// drawn: bad input throws InputError (exit 2) and leaves no file.
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/pipeline/render_step.hpp"
#include "dvp/render/output.hpp"
#include "frame_args.hpp"
#include "option_checks.hpp"

namespace dvp::cli {

namespace {

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp render run.json --step 40 -o step40.png",
                     "dvp render run.json --step 40 --backend gl -o step40-gl.png",
                     "dvp render run.json --step 40 -o step40.svg",
                     "dvp render run.json --step 80 --trail 3 -o step80-trail.png"});
  struct Args {
    std::string run, output, backend = "cairo", size = "1600x600", view;
    int step = 0;
    bool hdv_predictions = false;
    double trail_s = 0.0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("run", args->run, "Run record (run.json)")->required();
  cmd->add_option("--step", args->step, "Step to draw (0-based)")
      ->required()
      ->check(whole_number(0));
  cmd->add_option("--backend", args->backend,
                  "cairo (PNG/SVG/PDF) or gl (PNG; Mesa llvmpipe through EGL or OSMesa)")
      ->capture_default_str();
  cmd->add_option("--size", args->size, "Canvas WIDTHxHEIGHT in pixels (points for SVG/PDF)")
      ->capture_default_str();
  cmd->add_option(
      "--view", args->view,
      "Road window x0,x1,y0,y1 in metres (default: the scenario's, else fitted to the run)");
  cmd->add_flag("--hdv-predictions", args->hdv_predictions,
                "Also draw HDVs' constant-velocity predictions");
  add_trail_option(*cmd, args->trail_s);
  cmd->add_option("-o,--output", args->output, "Image to write: .png, .svg or .pdf")->required();
  cmd->callback([args] {
    pipeline::RenderStepOptions options;
    options.run = args->run;
    options.output = args->output;
    options.step = args->step;
    options.backend = parse_frame_backend(args->backend);
    render::check_output(args->output, options.backend);
    parse_frame_size(args->size, options.frame.width_px, options.frame.height_px);
    if (!args->view.empty()) options.frame.view = parse_view(args->view);
    options.frame.show_hdv_predictions = args->hdv_predictions;
    options.frame.trail_s = args->trail_s;
    const pipeline::RenderStepResult drawn = pipeline::render_step(options);
    // Which GL provider drew it (EGL or OSMesa, the driver and its version): a GL frame
    // differs with the driver, so the user is told what made this one.
    if (options.backend == render::Backend::kGl) {
      fmt::print("{}: drawn by {}\n", escape_control(args->output),
                 escape_control(drawn.gl_provider));
    }
  });
}

}  // namespace

const Command kRenderCommand{
    "render", "Draw one step of a run as a figure-style frame (PNG, SVG or PDF)", add_options};

}  // namespace dvp::cli
