#pragma once
// `dvp report` as a library call: for every scenario, simulate, write run.json, render
// every step, encode the video, write key frames, plots and the pages, check goldens,
// then write index.html. Use-cases run on `jobs` threads; each one's files depend only
// on its scenario and the options, so the output is the same for any `jobs` (except
// the timing table of index.html, see html.hpp).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"
#include "dvp/render/camera.hpp"
#include "dvp/render/frame.hpp"
#include "dvp/reports/html.hpp"
#include "dvp/reports/video_writer.hpp"

namespace dvp::pipeline {

// What a golden check of one use-case found. Images it wants shown (baseline, actual,
// diff of failing frames) it writes into `asset_dir` and names relative to the report
// folder (`asset_rel` is asset_dir relative to it, '/'-separated).
struct GoldenOutcome {
  golden::CaseStatus status = golden::CaseStatus::kMissing;
  std::string note;
  std::vector<reports::GoldenFrame> frames;
};
using GoldenChecker = std::function<GoldenOutcome(
    const record::RunRecord& run, const std::filesystem::path& scenario_file,
    const std::filesystem::path& asset_dir, const std::string& asset_rel)>;

// The golden check of `dvp golden check` for one use-case: the manifest's cases whose
// scenario file is `scenario_file` are drawn from the use-case's run (at the manifest's
// size, by each case's backend) and compared with their baselines; failing frames get
// baseline, actual and diff PNGs under asset_dir/golden/. A use-case the manifest does
// not list, or whose baselines are missing, is "no baseline". Throws InputError if the
// manifest cannot be read.
GoldenChecker manifest_golden_checker(const std::filesystem::path& manifest_file);

// What a golden check of one use-case reads, as text: for a report's cache key
// (report_cache.hpp), so a changed manifest or baseline redoes the use-cases it concerns.
using GoldenInputs = std::function<std::string(const std::filesystem::path& scenario_file)>;
// The manifest's text and, for each of the use-case's cases, its baseline's digest.
GoldenInputs manifest_golden_inputs(const std::filesystem::path& manifest_file);

struct ReportOptions {
  std::vector<std::filesystem::path> scenarios;
  std::filesystem::path out_dir = "out/report";
  int jobs = 1;
  // Video frames and key frames: readable marks and the HUD, in the camera's window
  // (follow keeps frame.width_px and fits the height to the road; fixed: camera_view).
  render::FrameOptions frame{1280, 480, std::nullopt, false, true, true};
  render::CameraMode camera = render::CameraMode::kFollow;
  std::optional<record::View> camera_view;
  render::Backend backend = render::Backend::kCairo;
  reports::VideoOptions video;
  bool webm = false;         // also encode VP9/WebM as a second <source>
  int key_frames = 5;        // evenly spaced, first and last included
  record::LoadOptions load;  // the work budget and `--set` overrides, for every scenario
  int thumbnail_width_px = 400;
  // run_report: also run every scenario with every MEV non-cooperative (IV.A) and show
  // both on its page, the second video in the first one's frame and camera window.
  bool non_cooperative = true;
  GoldenChecker golden;        // empty: golden status "not checked"
  GoldenInputs golden_inputs;  // what `golden` reads; empty: a checked use-case is never reused
  // run_report: reuse a use-case whose folder a report with the same inputs left
  // (report_cache.hpp); false makes every use-case anew.
  bool reuse = true;
  std::vector<std::pair<std::string, std::string>> versions;  // extra rows (e.g. dvpsim itself)
  // The page of one run of a sweep (reports::UseCasePage::variant, back_label).
  std::string variant;
  std::string back_label = "all use-cases";
};

// Progress of one use-case, reported from worker threads (calls are serialised).
struct ProgressEvent {
  int index = 0;  // into ReportOptions::scenarios
  int total = 0;
  std::string item;       // scenario name
  std::string stage;      // "simulate", "render+encode", "plots", "golden", "done", or kReused
  double fraction = 0.0;  // of this use-case, 0..1
};
// The stage of a use-case reused from an earlier report (its one event, fraction 1).
inline constexpr const char* kReused = "reused (unchanged since the last report)";
using ProgressFn = std::function<void(const ProgressEvent&)>;

struct UseCaseResult {
  reports::UseCasePage page;  // empty when reused
  reports::IndexEntry index;  // what index.html shows of it
  std::string outcome_line;   // outcome_line(name, metrics)
  std::vector<reports::StageTime> times;
  bool reused = false;  // its folder and page are those of an earlier report (nothing redone)
};

struct ReportResult {
  std::vector<UseCaseResult> use_cases;  // scenario order
  reports::ReportTotals totals;
  std::filesystem::path index;
};

// The scenarios of the built-in suite: every *.toml in `folder` except weights.toml,
// sorted by file name. Throws InputError if the folder is missing or has none.
std::vector<std::filesystem::path> suite_scenarios(const std::filesystem::path& folder);

// Key-frame steps: `count` steps evenly spaced over [0, steps - 1], first and last
// included, no duplicates.
std::vector<int> key_frame_steps(int steps, int count);

// Runs the whole report. Scenario errors (InputError) are raised before any work
// starts; an error in one use-case stops the report and is rethrown (the first in
// scenario order).
ReportResult run_report(const ReportOptions& options, const ProgressFn& progress = {});

// One use-case from a record already in memory (what run_report does after
// simulating): writes the assets under out_dir/<stem>/ and out_dir/<stem>.html;
// `non_cooperative`, when given, is the same scenario with every MEV non-cooperative
// (its video and outcome go beside the run's).
UseCaseResult report_use_case(
    const record::RunRecord& run, const std::string& scenario_file, const std::string& stem,
    const ReportOptions& options,
    const std::function<void(const std::string& stage, double fraction)>& progress = {},
    const record::RunRecord* non_cooperative = nullptr);

// What a use-case's page encodes: its run's frames in `shot`, and the encoder settings.
// The report draws them; the video benchmark (bench/report_video.cpp) draws the same to
// time encoding them alone, the report's floor.
struct PageVideo {
  render::FrameOptions frame;
  render::CameraShot shot;
  reports::VideoOptions video;
};
// The page's main video, of the cooperative run.
PageVideo main_video(const record::RunRecord& run, const ReportOptions& options);
// The second video, of the non-cooperative run, drawn in the main video's frame and with
// the camera made for the DVP `run` (same size, HUD and road window at every step, so
// the two compare by eye) at a faster preset; and the load that makes its scenario
// (every MEV non-cooperative).
PageVideo non_cooperative_video(const record::RunRecord& run, const ReportOptions& options);
record::LoadOptions non_cooperative_load(const ReportOptions& options);

// The index's overview moments of a run: the first step at which an MEV is in another
// lane than at the start, the step of the hardest braking of an MEV (below -3 m/s^2), the
// step of minimum separation, the last step; (label, step) in that order, a step once.
std::vector<std::pair<std::string, int>> moment_steps(const record::RunRecord& run,
                                                      const reports::RunMetrics& metrics);

}  // namespace dvp::pipeline
