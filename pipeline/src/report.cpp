// run_report: scenario -> simulate -> run.json -> frames -> video, key frames, figure,
// plots, golden check -> pages; use-cases in parallel on `jobs` threads.
#include "dvp/pipeline/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <set>
#include <system_error>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/staged_folder.hpp"
#include "dvp/base/worker_pool.hpp"
#include "dvp/image/png.hpp"
#include "dvp/pipeline/golden_frames.hpp"
#include "dvp/pipeline/run_video.hpp"
#include "dvp/record/criteria.hpp"
#include "dvp/render/cairo_backend.hpp"
#include "dvp/render/compose.hpp"
#include "dvp/render/gl_backend.hpp"
#include "dvp/render/hud.hpp"
#include "dvp/render/paper_figures.hpp"
#include "dvp/reports/draw_ahead.hpp"
#include "dvp/reports/metrics.hpp"
#include "dvp/reports/plot.hpp"
#include "dvp/reports/png_sequence.hpp"
#include "dvp/reports/step_data.hpp"
#include "dvp/sim/simulator.hpp"
#include "report_cache.hpp"

namespace dvp::pipeline {
namespace fs = std::filesystem;
using reports::file_stem_for;
using reports::StageTime;
using reports::UseCasePage;
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Fixed order of the stages in the totals table.
const std::vector<std::string>& stage_order() {
  static const std::vector<std::string> order{
      "simulate", "write run.json", "render", "encode",          "key frames",
      "figure",   "plots",          "golden", "non-cooperative", "page"};
  return order;
}

void add_time(std::vector<StageTime>& times, const std::string& stage, double seconds) {
  for (auto& t : times) {
    if (t.stage == stage) {
      t.seconds += seconds;
      return;
    }
  }
  times.push_back({stage, seconds});
}

}  // namespace

std::vector<fs::path> suite_scenarios(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError(folder.string(), "scenario folder does not exist");
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const auto& p = entry.path();
    if (entry.is_regular_file() && p.extension() == ".toml" && p.filename() != "weights.toml")
      out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  if (out.empty())
    throw InputError(folder.string(), "no scenario files (*.toml other than weights.toml)");
  return out;
}

std::vector<int> key_frame_steps(int steps, int count) {
  std::vector<int> out;
  if (steps <= 0 || count <= 0) return out;
  if (count == 1 || steps == 1) return {0};
  for (int i = 0; i < count; ++i) {
    const int s = static_cast<int>(std::lround(static_cast<double>(i) * (steps - 1) / (count - 1)));
    if (out.empty() || out.back() != s) out.push_back(s);
  }
  return out;
}

std::vector<std::pair<std::string, int>> moment_steps(const record::RunRecord& run,
                                                      const reports::RunMetrics& metrics) {
  std::vector<std::pair<std::string, int>> out;
  const int last = static_cast<int>(run.steps.size()) - 1;
  auto add = [&](std::string what, int step) {
    if (step < 0 || step > last) return;
    for (const auto& o : out) {
      if (o.second == step) return;
    }
    out.emplace_back(std::move(what), step);
  };
  if (run.steps.empty()) return out;
  const record::Road& road = run.scenario.road;
  const auto& start = run.steps.front().vehicles;
  // The first MEV whose centre is in another lane than at the start: the swerve.
  [&] {
    for (std::size_t k = 1; k < run.steps.size(); ++k) {
      const auto& now = run.steps[k].vehicles;
      for (std::size_t i = 0; i < now.size() && i < start.size(); ++i) {
        if (now[i].spec.kind == record::VehicleKind::kMev &&
            road.lane_at(now[i].state.y) != road.lane_at(start[i].state.y)) {
          add(fmt::format("{} changes lane", now[i].spec.id), static_cast<int>(k));
          return;
        }
      }
    }
  }();
  // The hardest braking of any MEV, when one brakes harder than gentle slowing.
  constexpr double kHardBrakingMps2 = -3.0;
  double least = kHardBrakingMps2;
  int at = -1;
  std::string who;
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    for (const auto& v : run.steps[k].vehicles) {
      if (v.spec.kind == record::VehicleKind::kMev && v.state.accel < least) {
        least = v.state.accel, at = static_cast<int>(k), who = v.spec.id;
      }
    }
  }
  if (at >= 0) add(fmt::format("{} brakes hardest ({:.1f} m/s\u00b2)", who, least), at);
  add("closest approach", metrics.min_separation.step);
  add("end", last);
  return out;
}

PageVideo main_video(const record::RunRecord& run, const ReportOptions& options) {
  return {options.frame,
          render::camera_shot(run, options.camera, options.frame, options.camera_view),
          options.video};
}

PageVideo non_cooperative_video(const record::RunRecord& run, const ReportOptions& options) {
  // The DVP video's frame, HUD and window at every step (its camera, made for the DVP
  // run), so the two side by side show the same stretch of road at the same scale.
  PageVideo v = main_video(run, options);
  // x264's veryfast preset (unless a faster one was asked for) keeps `dvp report` near
  // its time with this second video.
  if (v.video.preset != "ultrafast" && v.video.preset != "superfast") v.video.preset = "veryfast";
  return v;
}

record::LoadOptions non_cooperative_load(const ReportOptions& options) {
  record::LoadOptions load = options.load;
  load.overrides.push_back("vehicles.*.mode=non_cooperative");
  return load;
}

namespace {

// One use-case's stages, each timed into `result.times` (the order of stage_order()).
struct UseCaseWork {
  const record::RunRecord& run;
  const ReportOptions& options;
  fs::path asset_dir;
  std::string stem;
  UseCaseResult result;
  const std::function<void(const std::string&, double)>& progress;

  std::string rel(const std::string& file) const { return stem + "/" + file; }
  void report(const std::string& stage, double fraction) const {
    if (progress) progress(stage, fraction);
  }
  UseCasePage& page() { return result.page; }
};

// The width key frames are drawn at: what the page shows them at, two in a row.
constexpr int kKeyFrameWidthPx = 640;

// A key frame (or moment) at step `s`, saved beside the video; returns the seconds it
// took.
double save_key_frame(UseCaseWork& w, int s, const image::Image& frame, const PageVideo& page_video,
                      const std::vector<int>& keys,
                      const std::vector<std::pair<std::string, int>>& moments) {
  const auto& run = w.run;
  const auto t0 = Clock::now();
  const std::string file = fmt::format("key-{:05d}.png", s);
  // Drawn again at the width the page shows it, so its text is the size it is
  // in the video, not half of it: the same window of road, the height it needs
  // at that width (HUD band included).
  render::FrameOptions key_options =
      render::frame_at(page_video.frame, page_video.shot, static_cast<std::size_t>(s));
  const bool redraw = key_options.view && key_options.width_px > kKeyFrameWidthPx;
  if (redraw) {
    key_options.width_px = kKeyFrameWidthPx;
    key_options.height_px = render::kMaxFrameSidePx;
    key_options.height_px =
        render::fitted_height_px(run, *key_options.view, render::style_for(key_options));
  }
  image::write_png(redraw ? render::render_frame(run, s, key_options, w.options.backend) : frame,
                   w.asset_dir / file, reports::kFastPngLevel);
  const reports::KeyFrame key{s, run.steps[static_cast<std::size_t>(s)].t_s, w.rel(file)};
  if (std::find(keys.begin(), keys.end(), s) != keys.end()) w.page().key_frames.push_back(key);
  for (const auto& m : moments) {
    if (m.second == s) w.page().moments.push_back({m.first, key});
  }
  return seconds_since(t0);
}

// Moments in their order (first plan change, closest approach, end), not step order.
void sort_moments(std::vector<reports::Moment>& page_moments,
                  const std::vector<std::pair<std::string, int>>& moments) {
  std::sort(page_moments.begin(), page_moments.end(), [&](const auto& a, const auto& b) {
    auto rank = [&](const reports::Moment& m) {
      for (std::size_t i = 0; i < moments.size(); ++i) {
        if (moments[i].first == m.what) return i;
      }
      return moments.size();
    };
    return rank(a) < rank(b);
  });
}

// Every step drawn once and pushed to the encoders; key frames are those steps, drawn
// again at kKeyFrameWidthPx.
void encode_videos(UseCaseWork& w) {
  const auto& run = w.run;
  const auto& options = w.options;
  const PageVideo page_video = main_video(run, options);
  const render::FrameOptions& frame_options = page_video.frame;
  const render::CameraShot& shot = page_video.shot;
  const int steps = static_cast<int>(run.steps.size());
  const auto keys = key_frame_steps(steps, options.key_frames);
  const auto moments = moment_steps(run, w.page().metrics);
  std::set<int> key_set(keys.begin(), keys.end());
  for (const auto& m : moments) key_set.insert(m.second);
  reports::VideoOptions webm_options = page_video.video;
  webm_options.codec = reports::VideoCodec::kVp9;
  webm_options.crf = std::max(page_video.video.crf, 30);
  std::optional<reports::VideoWriter> mp4, webm;
  double key_s = 0.0;
  w.report("render+encode", 0.0);
  // Drawn ahead on a thread of their own (draw_ahead.hpp); pushed, and saved as key
  // frames, here in step order.
  reports::DrawAheadTimes times = reports::draw_ahead(
      steps,
      [&](int s) {
        return render::render_frame(
            run, s, render::frame_at(frame_options, shot, static_cast<std::size_t>(s)),
            options.backend);
      },
      [&](int s, const image::Image& frame) {
        if (!mp4) {
          mp4.emplace(w.asset_dir / "video.mp4", frame.width, frame.height, page_video.video);
          if (options.webm)
            webm.emplace(w.asset_dir / "video.webm", frame.width, frame.height, webm_options);
        }
        mp4->push(frame);
        if (webm) webm->push(frame);
        if (key_set.count(s)) key_s += save_key_frame(w, s, frame, page_video, keys, moments);
        w.report("render+encode", 0.8 * (s + 1) / steps);
      });
  const auto t0 = Clock::now();
  if (mp4) mp4->close();
  if (webm) webm->close();
  // The encoding thread's time, key frames apart; drawing overlaps it (both are busy
  // times, so render + encode is more than the stage's wall time).
  const double encode_s = times.consume_s - key_s + seconds_since(t0);
  w.page().video_mp4 = w.rel("video.mp4");
  if (options.webm) w.page().video_webm = w.rel("video.webm");
  w.page().duration_s = static_cast<double>(steps) / options.video.fps;
  w.page().fps = options.video.fps;
  sort_moments(w.page().moments, moments);
  add_time(w.result.times, "render", times.draw_s);
  add_time(w.result.times, "encode", encode_s);
  add_time(w.result.times, "key frames", key_s);
}

// Thumbnail: the step of minimum separation (the moment that matters), else the middle,
// in the window of that step's vehicles and plans (the scenario's [view] if it has one):
// the whole run at 400 px would be a sliver of road.
void write_thumbnail(UseCaseWork& w, render::FrameOptions frame_options) {
  const auto t0 = Clock::now();
  const int steps = static_cast<int>(w.run.steps.size());
  const int min_step = w.page().metrics.min_separation.step;
  const int step = min_step >= 0 ? min_step : steps / 2;
  if (!frame_options.view && !w.run.scenario.view) {
    frame_options.view = render::fit_view(w.run, step, step);
    frame_options.height_px =
        render::fitted_height_px(w.run, *frame_options.view, render::style_for(frame_options));
  }
  image::write_png(render::render_thumbnail(w.run, step, frame_options,
                                            w.options.thumbnail_width_px, w.options.backend),
                   w.asset_dir / "thumb.png", reports::kFastPngLevel);
  w.page().thumbnail = w.rel("thumb.png");
  add_time(w.result.times, "key frames", seconds_since(t0));
}

// The paper figure the use-case reproduces, by the same rule as `dvp figures` and the
// golden figure cases (render::paper_figure_spec), in Cairo.
void write_figure(UseCaseWork& w, const std::string& scenario_file) {
  const render::PaperFigure* figure =
      render::paper_figure_for(fs::path(scenario_file).filename().string());
  if (figure == nullptr) return;
  const auto t0 = Clock::now();
  w.report("figure", 0.82);
  render::FigureSpec spec = render::paper_figure_spec(figure->number, w.run);
  spec.width_px = 1200;
  image::write_png(render::draw_cairo(render::compose_figure(spec)), w.asset_dir / "figure.png",
                   reports::kFastPngLevel);
  w.page().figure_image = w.rel("figure.png");
  add_time(w.result.times, "figure", seconds_since(t0));
}

void write_plots(UseCaseWork& w) {
  const auto t0 = Clock::now();
  w.report("plots", 0.85);
  for (const auto& plot : reports::run_plots(w.run)) {
    const std::string file = "plot-" + plot.stem + ".svg";
    write_file_atomically(w.asset_dir / file, reports::plot_svg(plot.spec));
    reports::PlotLink link{plot.spec.title, w.rel(file), reports::plot_window(plot.spec), {}};
    for (const auto& series : plot.spec.series) {
      if (series.y.size() == w.run.steps.size()) link.values.emplace_back(series.label, series.y);
    }
    w.page().plots.push_back(std::move(link));
  }
  add_time(w.result.times, "plots", seconds_since(t0));
}

// The non-cooperative run beside this one: its outcome and a video in the DVP video's
// frame and camera window.
void encode_non_cooperative(UseCaseWork& w, const record::RunRecord& nc) {
  const auto t0 = Clock::now();
  w.report("non-cooperative", 0.9);
  const PageVideo v = non_cooperative_video(w.run, w.options);
  write_run_video(nc, v.frame, v.shot, w.options.backend, w.asset_dir / "video-nc.mp4", v.video);
  record::write_run(nc, w.asset_dir / "run-nc.json");
  w.page().non_cooperative = reports::Comparison{
      reports::compute_metrics(nc), w.rel("video-nc.mp4"),
      static_cast<double>(nc.steps.size()) / w.options.video.fps, w.rel("run-nc.json")};
  add_time(w.result.times, "non-cooperative", seconds_since(t0));
}

void check_golden(UseCaseWork& w, const std::string& scenario_file) {
  const auto t0 = Clock::now();
  if (w.options.golden) {
    w.report("golden", 0.92);
    GoldenOutcome golden = w.options.golden(w.run, scenario_file, w.asset_dir, w.stem);
    w.page().golden = golden.status;
    w.page().golden_note = std::move(golden.note);
    w.page().golden_frames = std::move(golden.frames);
  }
  add_time(w.result.times, "golden", seconds_since(t0));
}

}  // namespace

UseCaseResult report_use_case(const record::RunRecord& run, const std::string& scenario_file,
                              const std::string& stem, const ReportOptions& options,
                              const std::function<void(const std::string&, double)>& progress,
                              const record::RunRecord* non_cooperative) {
  // The cameras refuse a frame too large to draw (a tall road under the follow camera):
  // asked first, so a refused use-case leaves no folder and no run.json behind.
  (void)main_video(run, options);
  // Its files are written into a staging folder that takes the place of DIR/<stem> once
  // all are there: a use-case that fails part-way (an encoder error, a full disk) leaves
  // no run.json or video of its own, and the folder of an earlier report as it was.
  StagedFolder staged(options.out_dir / stem, StagedFolder::Mode::kReplace);
  UseCaseWork w{run, options, staged.path(), stem, {}, progress};

  UseCasePage& page = w.page();
  page.name = run.scenario.name;
  page.title = run.scenario.title;
  page.figure = run.scenario.figure;
  page.variant = options.variant;
  page.back_label = options.back_label;
  // Named by its folder and file ("scenarios/fig4_five_mevs.toml"), not the absolute
  // path, so pages read the same on every machine.
  const fs::path file(scenario_file);
  page.scenario_file = (file.parent_path().filename() / file.filename()).generic_string();
  page.page = stem + ".html";

  auto t0 = Clock::now();
  try {
    record::write_run(run, w.asset_dir / "run.json");
    page.run_json = w.rel("run.json");
    add_time(w.result.times, "write run.json", seconds_since(t0));
    page.metrics = reports::compute_metrics(run);
    page.step_data = reports::step_data_json(run);
    for (const auto& c : record::evaluate_criteria(run))
      page.criteria.push_back({c.description, c.measured, c.pass, c.detail, c.paper, c.open});

    encode_videos(w);
    render::FrameOptions thumb = options.frame;
    thumb.hud = false;
    write_thumbnail(w, thumb);
    write_figure(w, scenario_file);
    write_plots(w);
    check_golden(w, scenario_file);
    if (non_cooperative != nullptr) encode_non_cooperative(w, *non_cooperative);
  } catch (const InputError&) {
    staged.rethrow_naming_target();
  }

  t0 = Clock::now();
  staged.commit();
  write_file_atomically(options.out_dir / page.page, reports::use_case_html(page));
  add_time(w.result.times, "page", seconds_since(t0));
  w.result.outcome_line = reports::outcome_line(page.name, page.metrics);
  w.result.index = reports::index_entry(page);
  return std::move(w.result);
}

namespace {

void validate_report_options(const ReportOptions& options) {
  reports::validate(options.video);
  if (options.jobs < 1)
    throw InputError("--jobs", fmt::format("expected at least 1, got {}", options.jobs));
  if (options.scenarios.empty()) throw InputError("dvp report", "no scenarios given");
  if (options.frame.width_px <= 0 || options.frame.height_px <= 0) {
    throw InputError("--size", fmt::format("expected a positive size, got {}x{}",
                                           options.frame.width_px, options.frame.height_px));
  }
}

// Every scenario loaded (and its non-cooperative twin), each with the unique file stem
// of its page.
struct LoadedScenarios {
  std::vector<record::Scenario> scenarios, non_cooperative;
  std::vector<std::string> stems;
};

LoadedScenarios load_scenarios(const ReportOptions& options) {
  LoadedScenarios out;
  const record::LoadOptions nc_load = non_cooperative_load(options);
  std::map<std::string, int> used;
  for (const auto& file : options.scenarios) {
    out.scenarios.push_back(record::load_scenario(file, options.load));
    if (options.non_cooperative)
      out.non_cooperative.push_back(record::load_scenario(file, nc_load));
    std::string stem = file_stem_for(out.scenarios.back().name);
    if (stem == "index") stem += "_";
    const int n = ++used[stem];
    if (n > 1) stem += fmt::format("-{}", n);
    out.stems.push_back(std::move(stem));
  }
  return out;
}

// Creates the report folder; returns whether it existed before.
bool make_report_folder(const fs::path& out_dir) {
  std::error_code ec;
  const bool existed = fs::exists(out_dir, ec);
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir)) {
    throw InputError(out_dir.string(), fmt::format("cannot create the report folder: {}",
                                                   ec ? ec.message() : "not a folder"));
  }
  return existed;
}

// Longest first (steps, the frames to draw and encode, are most of a use-case's cost):
// the last use-case to start is then a short one, and the jobs finish together. Pages
// are filed by index, so the order changes the wall time only.
std::vector<std::size_t> longest_first(const std::vector<record::Scenario>& scenarios) {
  std::vector<std::size_t> order(scenarios.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return scenarios[a].steps() > scenarios[b].steps();
  });
  return order;
}

using StageProgress = std::function<void(const std::string&, double)>;

// One use-case of the report: simulated (and its non-cooperative twin), then its page.
UseCaseResult simulate_use_case(const LoadedScenarios& loaded, std::size_t idx,
                                const ReportOptions& options,
                                const sim::SimulatorOptions& sim_options,
                                const StageProgress& emit) {
  emit("simulate", 0.0);
  const auto t0 = Clock::now();
  const record::RunRecord run = sim::simulate(loaded.scenarios[idx], sim_options);
  const double sim_s = seconds_since(t0);
  std::optional<record::RunRecord> nc;
  double nc_s = 0.0;
  if (options.non_cooperative) {
    const auto t1 = Clock::now();
    nc = sim::simulate(loaded.non_cooperative[idx], sim_options);
    nc_s = seconds_since(t1);
  }
  UseCaseResult r = report_use_case(run, options.scenarios[idx].string(), loaded.stems[idx],
                                    options, emit, nc ? &*nc : nullptr);
  r.times.insert(r.times.begin(), StageTime{"simulate", sim_s});
  add_time(r.times, "non-cooperative", nc_s);
  emit("done", 1.0);
  return r;
}

// The stages' times summed over the use-cases, in stage_order().
std::vector<StageTime> stage_totals(const std::vector<UseCaseResult>& use_cases) {
  std::vector<StageTime> stages;
  for (const auto& stage : stage_order()) {
    double sum = 0.0;
    for (const auto& u : use_cases) {
      for (const auto& t : u.times) sum += t.stage == stage ? t.seconds : 0.0;
    }
    stages.push_back({stage, sum});
  }
  return stages;
}

// The index's versions table: the caller's rows, then what made the pictures and videos.
std::vector<std::pair<std::string, std::string>> report_versions(const ReportOptions& options) {
  std::vector<std::pair<std::string, std::string>> versions = options.versions;
  // Renderer libraries and the font (what golden/baselines/VERSIONS records).
  for (const auto& [lib, version] : pipeline::machine_versions())
    versions.emplace_back(lib, version);
  // What drew the GL frames (the golden GL cases, or every frame with --backend gl).
  if (options.backend == render::Backend::kGl || options.golden) {
    versions.emplace_back("GL provider", render::gl_provider_description());
  }
  versions.emplace_back("FFmpeg", reports::libav_versions());
  versions.emplace_back(
      "video encoder",
      fmt::format("{} (crf {}, preset {}, {} fps)", reports::encoder_name(options.video.codec),
                  options.video.crf, options.video.preset, options.video.fps));
  versions.emplace_back("fmt", fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100,
                                           FMT_VERSION % 100));
  versions.emplace_back("compiler", __VERSION__);
  return versions;
}

}  // namespace

ReportResult run_report(const ReportOptions& options, const ProgressFn& progress) {
  const auto wall0 = Clock::now();
  validate_report_options(options);
  // Load everything first: a bad scenario is reported before any work starts.
  const LoadedScenarios loaded = load_scenarios(options);
  const bool existed = make_report_folder(options.out_dir);

  const int total = static_cast<int>(loaded.scenarios.size());
  std::mutex progress_mutex;
  auto emit = [&](int index, const std::string& stage, double fraction) {
    if (!progress) return;
    std::lock_guard lock(progress_mutex);
    progress(
        {index, total, loaded.scenarios[static_cast<std::size_t>(index)].name, stage, fraction});
  };

  std::vector<std::optional<UseCaseResult>> results(loaded.scenarios.size());
  std::vector<std::exception_ptr> errors(loaded.scenarios.size());
  const std::vector<std::size_t> order = longest_first(loaded.scenarios);
  std::atomic<bool> stop{false};
  const int jobs = std::min(options.jobs, total);
  const auto versions = report_versions(options);
  sim::SimulatorOptions sim_options;
  sim_options.threads = jobs > 1 ? 1 : 0;  // use-cases already occupy the cores
  // After an error the use-cases left are skipped; the first failed one is rethrown.
  parallel_for(order.size(), jobs, [&](int, std::size_t n) {
    if (stop) return;
    const std::size_t idx = order[n];
    const int i = static_cast<int>(idx);
    try {
      const std::string& stem = loaded.stems[idx];
      const std::string key = use_case_key(
          loaded.scenarios[idx], options.non_cooperative ? &loaded.non_cooperative[idx] : nullptr,
          options.scenarios[idx], stem, options, versions);
      if (options.reuse) results[idx] = reused_use_case(options.out_dir, stem, key);
      if (results[idx]) {
        emit(i, kReused, 1.0);
        return;
      }
      results[idx] =
          simulate_use_case(loaded, idx, options, sim_options,
                            [&](const std::string& stage, double f) { emit(i, stage, f); });
      keep_use_case(options.out_dir, stem, key, *results[idx]);
    } catch (...) {
      errors[idx] = std::current_exception();
      stop = true;
    }
  });
  for (const auto& e : errors) {
    if (!e) continue;
    // A report folder this run made goes with it (the use-cases done before are of a
    // report that never got its index).
    std::error_code ec;
    if (!existed) fs::remove_all(options.out_dir, ec);
    std::rethrow_exception(e);
  }

  ReportResult out;
  std::vector<reports::IndexEntry> entries;
  for (auto& r : results) {
    entries.push_back(r->index);
    out.use_cases.push_back(std::move(*r));
  }
  out.totals.stages = stage_totals(out.use_cases);
  out.totals.jobs = jobs;
  out.totals.versions = versions;
  out.index = options.out_dir / "index.html";
  out.totals.wall_s = seconds_since(wall0);
  write_file_atomically(out.index, index_html(entries, out.totals));
  return out;
}

}  // namespace dvp::pipeline
