// dvp figures [-o DIR] [--scenarios DIR] [--only 1,3] [--width PX] [--threads N]
// Runs the paper's use-cases and writes fig1..fig5 as PDF, SVG and PNG, laid out like
// the paper (render/include/dvp/render/paper_figures.hpp says which steps and why).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/output.hpp"
#include "dvp/render/paper_figures.hpp"
#include "dvp/sim/scenario.hpp"
#include "dvp/sim/simulator.hpp"
#include "option_checks.hpp"

#ifndef DVP_SOURCE_DIR
#error "cli/CMakeLists.txt defines DVP_SOURCE_DIR"
#endif

namespace dvp::cli {

void add_figures_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("figures", "Regenerate the paper's Fig. 1-5 (PDF, SVG and PNG)");
  struct Args {
    std::string out = "out/figures";
    std::string scenarios = DVP_SOURCE_DIR "/scenarios";
    std::vector<int> only;
    int width_px = 1200;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("-o,--output", args->out, "Folder to write fig1.pdf, fig1.svg, fig1.png, ...")
      ->capture_default_str();
  cmd->add_option("--scenarios", args->scenarios, "Folder with the fig*.toml use-cases")
      ->capture_default_str();
  cmd->add_option("--only", args->only, "Just these figure numbers (e.g. --only 1,3)")
      ->delimiter(',')
      ->check(whole_number(1, 5));
  cmd->add_option("--width", args->width_px, "Figure width in pixels (points in PDF/SVG)")
      ->check(whole_number(200, 8000))
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Planning threads (0: all cores)")
      ->check(whole_number(0));
  cmd->callback([args] {
    const std::set<int> only(args->only.begin(), args->only.end());  // 1..5 (checked)
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(args->out, ec) && !fs::is_directory(args->out, ec)) {
      throw InputError(args->out, "cannot write figures: exists and is not a folder");
    }
    // Load every scenario first so a missing or bad file stops before any work and
    // before the output folder is created.
    struct Job {
      render::PaperFigure figure;
      sim::Scenario scenario;
    };
    std::vector<Job> jobs;
    for (const auto& f : render::paper_figures()) {
      if (!only.empty() && only.count(f.number) == 0) continue;
      jobs.push_back(
          {f, sim::load_scenario(std::filesystem::path(args->scenarios) / f.scenario_file)});
    }
    fs::create_directories(args->out, ec);
    if (!fs::is_directory(args->out, ec)) {
      throw InputError(args->out, fmt::format("cannot create the output folder: {}", ec.message()));
    }
    for (const auto& job : jobs) {
      const sim::RunRecord run = sim::simulate(job.scenario, {args->threads});
      render::FigureSpec spec = render::paper_figure_spec(job.figure.number, run);
      spec.width_px = args->width_px;
      const render::Scene scene = render::compose_figure(spec);
      const auto base = std::filesystem::path(args->out) / fmt::format("fig{}", job.figure.number);
      std::string steps;
      for (const auto& p : spec.panels)
        steps += (steps.empty() ? "" : ",") + std::to_string(p.step);
      for (const char* ext : {".pdf", ".svg", ".png"})
        render::write_scene(scene, base.string() + ext);
      fmt::print("Fig. {}: {} steps {} -> {}.{{pdf,svg,png}}\n", job.figure.number,
                 escape_control(job.scenario.name), steps, escape_control(base.string()));
    }
  });
}

}  // namespace dvp::cli
