#include "dvp/pipeline/figures.hpp"

#include <fmt/format.h>

#include <system_error>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/output.hpp"
#include "dvp/render/paper_figures.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;

void write_paper_figures(const FiguresOptions& options,
                         const std::function<void(const FigureWritten&)>& written) {
  std::error_code ec;
  if (fs::exists(options.out_dir, ec) && !fs::is_directory(options.out_dir, ec)) {
    throw InputError(options.out_dir.string(), "cannot write figures: exists and is not a folder");
  }
  struct Job {
    render::PaperFigure figure;
    record::Scenario scenario;
  };
  std::vector<Job> jobs;
  for (const auto& f : render::paper_figures()) {
    if (!options.only.empty() && options.only.count(f.number) == 0) continue;
    jobs.push_back({f, record::load_scenario(options.scenarios_dir / f.scenario_file)});
  }
  fs::create_directories(options.out_dir, ec);
  if (!fs::is_directory(options.out_dir, ec)) {
    throw InputError(options.out_dir.string(),
                     fmt::format("cannot create the output folder: {}", ec.message()));
  }
  for (const auto& job : jobs) {
    const record::RunRecord run = sim::simulate(job.scenario, {options.threads});
    render::FigureSpec spec = render::paper_figure_spec(job.figure.number, run);
    spec.width_px = options.width_px;
    const render::Scene scene = render::compose_figure(spec);
    FigureWritten out{job.figure.number, job.scenario.name, "",
                      options.out_dir / fmt::format("fig{}", job.figure.number)};
    for (const auto& p : spec.panels) {
      if (!out.steps.empty()) out.steps += ',';
      out.steps += std::to_string(p.step);
    }
    for (const char* ext : {".pdf", ".svg", ".png"})
      render::write_scene(scene, out.base.string() + ext);
    if (written) written(out);
  }
}

}  // namespace dvp::pipeline
