// dvp figures [-o DIR] [--scenarios DIR] [--only 1,3] [--width PX] [--threads N]
// Runs the paper's use-cases and writes fig1..fig5 as PDF, SVG and PNG, laid out like
// the paper (render/include/dvp/render/paper_figures.hpp says which steps and why).
#include "dvp/pipeline/figures.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dvp/base/printable.hpp"
#include "option_checks.hpp"
#include "scenario_args.hpp"

namespace dvp::cli {
namespace fs = std::filesystem;

namespace {

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp figures -o figures", "dvp figures --only 1,3 -o figures"});
  struct Args {
    std::string out = "out/figures";
    std::string scenarios;  // default: the tree's (tree_in_use)
    std::vector<int> only;
    int width_px = 1200;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("-o,--output", args->out, "Folder to write fig1.pdf, fig1.svg, fig1.png, ...")
      ->capture_default_str();
  cmd->add_option(
      "--scenarios", args->scenarios,
      "Folder with the fig*.toml use-cases (default: scenarios/ of the checkout around the current "
      "folder, else the built-in one)");
  cmd->add_option("--only", args->only, "Just these figure numbers (e.g. --only 1,3)")
      ->delimiter(',')
      ->check(whole_number(1, 5));
  cmd->add_option("--width", args->width_px, "Figure width in pixels (points in PDF/SVG)")
      ->check(whole_number(200, 8000))
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Planning threads (0: all cores)")
      ->check(whole_number(0));
  cmd->callback([args] {
    pipeline::FiguresOptions options;
    options.scenarios_dir =
        args->scenarios.empty() ? tree_in_use().scenarios_dir() : fs::path(args->scenarios);
    options.out_dir = args->out;
    options.only = std::set<int>(args->only.begin(), args->only.end());  // 1..5 (checked)
    options.width_px = args->width_px;
    options.threads = args->threads;
    pipeline::write_paper_figures(options, [](const pipeline::FigureWritten& f) {
      fmt::print("Fig. {}: {} steps {} -> {}.{{pdf,svg,png}}\n", f.number,
                 escape_control(f.scenario), f.steps, escape_control(f.base.string()));
    });
  });
}

}  // namespace

const Command kFiguresCommand{"figures", "Regenerate the paper's Fig. 1-5 (PDF, SVG and PNG)",
                              add_options};

}  // namespace dvp::cli
