#pragma once
// `dvp figures` as a library call: the paper's Fig. 1-5, each simulated from its use-case
// and laid out by render::paper_figure_spec (the rule golden's figure cases and the
// report's figure.png use too), written as PDF, SVG and PNG.
#include <filesystem>
#include <functional>
#include <set>
#include <string>

namespace dvp::pipeline {

struct FiguresOptions {
  std::filesystem::path scenarios_dir;
  std::filesystem::path out_dir;
  std::set<int> only;  // figure numbers; empty: all five
  int width_px = 1200;
  int threads = 0;
};

struct FigureWritten {
  int number = 0;
  std::string scenario;        // its name
  std::string steps;           // the panels' steps, "0,1,2,3"
  std::filesystem::path base;  // out_dir/figN (.pdf, .svg, .png)
};

// Loads every chosen scenario before creating anything (a bad one is an InputError and
// leaves no folder), then writes each figure, calling `written` after each.
void write_paper_figures(const FiguresOptions& options,
                         const std::function<void(const FigureWritten&)>& written);

}  // namespace dvp::pipeline
