// dvp report [SCENARIOS...] [-o DIR] [--jobs N] [--size WxH] [--backend cairo|gl]
//            [--fps N] [--crf N] [--preset P] [--webm] [--manifest FILE] [--no-golden]
//            [--camera follow|fit|fixed] [--view x0,x1,y0,y1] [--no-non-cooperative] [--verbose]
// The main job: every use-case (default: the built-in suite, scenarios/*.toml except
// weights.toml) is simulated, recorded, rendered, encoded, checked against the golden
// baselines of golden/manifest.toml and summarised in
// DIR/index.html (default out/report). Progress goes to stderr: a bar with stage, item
// and ETA on a terminal, plain lines otherwise. stdout gets one outcome line per
// use-case (scenario order, whatever --jobs) and a final line with the counts and the
// path of index.html.
#include "dvp/pipeline/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/reports/video_writer.hpp"
#include "frame_args.hpp"
#include "option_checks.hpp"
#include "progress_bar.hpp"
#include "scenario_args.hpp"

namespace dvp::cli {
namespace fs = std::filesystem;
namespace {

// Turns ProgressEvents into a redrawn bar of the use-cases' mean fraction (terminal) or
// one line per stage change, through the commands' one ProgressBar.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(int total)
      : bar_("report"),
        fractions_(total, 0.0),
        stages_(total),
        start_(std::chrono::steady_clock::now()) {}

  void operator()(const pipeline::ProgressEvent& e) {
    const auto i = static_cast<std::size_t>(e.index);
    fractions_[i] = e.fraction;
    const bool stage_changed = stages_[i] != e.stage;
    stages_[i] = e.stage;
    double done = 0.0;
    int finished = 0;
    for (const double f : fractions_) {
      done += f;
      finished += f >= 1.0 ? 1 : 0;
    }
    const double overall = done / static_cast<double>(fractions_.size());
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (bar_.terminal()) {
      const std::string eta =
          overall > 0.02 ? format_duration(elapsed * (1.0 - overall) / overall) : std::string("--");
      bar_.redraw(fmt::format("{} {:3.0f}% {}/{} {}: {} ETA {}", bar_cells(overall, 28),
                              100.0 * overall, finished, e.total, escape_control(e.item), e.stage,
                              eta));
    } else if (stage_changed) {
      bar_.print_line(fmt::format("[{}/{}] {}: {} ({} elapsed)", e.index + 1, e.total,
                                  escape_control(e.item), e.stage, format_duration(elapsed)));
    }
  }

  void finish() { bar_.finish_line(); }

 private:
  ProgressBar bar_;
  std::vector<double> fractions_;
  std::vector<std::string> stages_;
  std::chrono::steady_clock::time_point start_;
};

struct Args {
  std::vector<std::string> scenarios;
  std::string output = "out/report", backend = "cairo", size = "1280x480", preset = "medium",
              camera = "follow", view;
  int jobs = 0, fps = 25, crf = 18, threads = 0;
  std::string manifest;  // default: the tree's (tree_in_use)
  bool webm = false, no_golden = false, no_non_cooperative = false, verbose = false, fresh = false;
  ScenarioArgs scenario_args;
};

void add_report_options(CLI::App& cmd, Args& args) {
  cmd.add_option("scenarios", args.scenarios,
                 "Scenario files (default: the built-in suite in scenarios/)");
  cmd.add_option("-o,--output", args.output, "Report folder (index.html and one page per use-case)")
      ->capture_default_str();
  cmd.add_option("--jobs", args.jobs,
                 "Use-cases run in parallel, 0: one per core (the output does not depend on it)")
      ->check(whole_number(0))
      ->capture_default_str();
  cmd.add_option("--size", args.size,
                 "Video frame WIDTHxHEIGHT in pixels (--camera follow keeps the width only)")
      ->capture_default_str();
  add_camera_options(cmd, args.camera, args.view);
  cmd.add_option("--backend", args.backend, "cairo or gl (Mesa llvmpipe through EGL or OSMesa)")
      ->capture_default_str();
  cmd.add_option("--fps", args.fps, "Video frames per second")
      ->check(whole_number(1, 1000))
      ->capture_default_str();
  cmd.add_option("--crf", args.crf, "H.264 constant rate factor 0..51")
      ->check(whole_number(0, 51))
      ->capture_default_str();
  cmd.add_option("--preset", args.preset, "x264 preset")->capture_default_str();
  cmd.add_option("--threads", args.threads,
                 "Threads of each video encoder, 0 = 1.5 per core as x264 chooses (the bytes "
                 "depend on the count)")
      ->check(whole_number(0, reports::kMaxEncoderThreads))
      ->capture_default_str();
  cmd.add_flag("--webm", args.webm, "Also encode VP9/WebM as a second <source>");
  cmd.add_option("--manifest", args.manifest,
                 "Golden manifest to check the use-cases against (default: golden/manifest.toml "
                 "of the checkout "
                 "around the current folder, else the built-in one)");
  cmd.add_flag("--no-golden", args.no_golden, "Skip the golden check");
  cmd.add_flag("--no-non-cooperative", args.no_non_cooperative,
               "Skip the second run of each use-case with every MEV non-cooperative");
  cmd.add_flag("--fresh", args.fresh,
               "Make every use-case anew, also those unchanged since the last report in the "
               "folder (by default they are reused)");
  add_scenario_options(cmd, args.scenario_args);
  cmd.add_flag("--verbose", args.verbose, "Show the encoder's (libav*, libx264) own log on stderr");
}

pipeline::ReportOptions report_options(const Args& args) {
  pipeline::ReportOptions options;
  if (args.scenarios.empty()) {
    options.scenarios = pipeline::suite_scenarios(tree_in_use().scenarios_dir());
  } else {
    options.scenarios.assign(args.scenarios.begin(), args.scenarios.end());
  }
  options.out_dir = args.output;
  options.jobs = args.jobs > 0
                     ? args.jobs
                     : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  parse_frame_size(args.size, options.frame.width_px, options.frame.height_px);
  options.backend = parse_frame_backend(args.backend);
  options.camera = parse_frame_camera(args.camera);
  options.camera_view = camera_window(options.camera, args.view);
  options.video.fps = args.fps;
  options.video.crf = args.crf;
  options.video.preset = args.preset;
  options.video.threads = args.threads;
  options.webm = args.webm;
  options.non_cooperative = !args.no_non_cooperative;
  options.reuse = !args.fresh;
  options.load = args.scenario_args.load_options();
  if (!args.no_golden) {
    const fs::path manifest =
        args.manifest.empty() ? tree_in_use().manifest() : fs::path(args.manifest);
    options.golden = pipeline::manifest_golden_checker(manifest);
    options.golden_inputs = pipeline::manifest_golden_inputs(manifest);
  }
  return options;
}

// Runs the report with the progress bar on stderr (closed however the report ends).
pipeline::ReportResult run_with_progress(const pipeline::ReportOptions& options) {
  ProgressPrinter printer(static_cast<int>(options.scenarios.size()));
  pipeline::ReportResult result;
  try {
    result = pipeline::run_report(options, [&](const pipeline::ProgressEvent& e) { printer(e); });
  } catch (...) {
    printer.finish();
    throw;
  }
  printer.finish();
  return result;
}

// One outcome line per use-case, then the counts and the index; a golden drift fails.
void print_report(const pipeline::ReportResult& result) {
  int collided = 0, golden_failed = 0, lane_changes = 0;
  for (const auto& u : result.use_cases) {
    fmt::print("{}\n", escape_control(u.outcome_line));
    collided += u.index.collisions > 0 ? 1 : 0;
    golden_failed += u.index.golden_failed ? 1 : 0;
    lane_changes += u.index.lane_changes;
  }
  fmt::print(
      "report: {} use-cases, {} with collisions, {} lane changes, {} golden failures, {:.1f} s "
      "-> {}\n",
      result.use_cases.size(), collided, lane_changes, golden_failed, result.totals.wall_s,
      escape_control(result.index.string()));
  if (golden_failed > 0) {
    throw CheckFailed(fmt::format("{} use-case(s) drifted from their golden images; see {}",
                                  golden_failed, result.index.string()));
  }
}

void add_options(CLI::App* cmd) {
  set_examples(cmd, {"dvp report -o out/report",
                     "dvp report scenarios/fig4_five_mevs.toml --no-non-cooperative -o out/fig4"});
  auto args = std::make_shared<Args>();
  add_report_options(*cmd, *args);
  cmd->callback([args] {
    reports::set_libav_logging(args->verbose);
    print_report(run_with_progress(report_options(*args)));
  });
}

}  // namespace

const Command kReportCommand{
    "report", "Run every use-case and write videos, plots and an HTML summary", add_options};

}  // namespace dvp::cli
