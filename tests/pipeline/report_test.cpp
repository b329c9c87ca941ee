// run_report end to end on small scenarios: every linked file exists, scenario text is
// escaped, the video matches the run, and --jobs does not change the output.
#include "dvp/pipeline/report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "dvp/base/error.hpp"
#include "dvp/sim/simulator.hpp"

namespace fs = std::filesystem;
using namespace dvp;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / fmt::format("dvp-report-test-{}-{}", name, ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A short use-case (0.4 s: 10 updates, 11 recorded steps): two MEVs and an obstacle, like Fig. 1.
fs::path write_scenario(const fs::path& dir, const std::string& name, const std::string& title,
                        const std::string& figure) {
  const fs::path file = dir / (name + ".toml");
  std::ofstream(file) << fmt::format(R"(name = "{}"
title = '{}'
figure = "{}"
duration_s = 0.4
seed = 1

[road]
lanes = 3
lane_width_m = 2.5

[[vehicles]]
id = "M1"
kind = "mev"
lane = 0
x = 0.0
speed = 15.0

[[vehicles]]
id = "M2"
kind = "mev"
lane = 1
x = 0.0
speed = 15.0

[[vehicles]]
id = "H1"
kind = "hdv"
lane = 0
x = 22.0
speed = 0.0
)",
                                     name, title, figure);
  return file;
}

pipeline::ReportOptions small_options(const fs::path& out, std::vector<fs::path> scenarios,
                                      int jobs) {
  pipeline::ReportOptions o;
  o.scenarios = std::move(scenarios);
  o.out_dir = out;
  o.jobs = jobs;
  o.frame.width_px = 320;
  o.frame.height_px = 120;
  o.thumbnail_width_px = 160;
  o.key_frames = 3;
  o.video.preset = "veryfast";
  return o;
}

std::vector<std::string> linked_files(const std::string& html) {
  static const std::regex attr(R"re((?:src|href|poster)="([^"]*)")re");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attr); it != std::sregex_iterator();
       ++it) {
    const std::string link = (*it)[1];
    if (link.rfind("data:", 0) == 0) continue;
    out.push_back(link);
  }
  return out;
}

std::string without_timing(std::string html) {
  const auto a = html.find("<!-- timing:begin -->");
  const auto b = html.find("<!-- timing:end -->");
  if (a != std::string::npos && b != std::string::npos) html.erase(a, b - a);
  return html;
}

std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), root).generic_string();
    out[rel] = rel == "index.html" ? without_timing(slurp(e.path())) : slurp(e.path());
  }
  return out;
}

}  // namespace

TEST(ReportPipeline, KeyFrameStepsAreEvenlySpacedWithEnds) {
  EXPECT_EQ(pipeline::key_frame_steps(100, 5), (std::vector<int>{0, 25, 50, 74, 99}));
  EXPECT_EQ(pipeline::key_frame_steps(3, 5), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(pipeline::key_frame_steps(1, 5), (std::vector<int>{0}));
  EXPECT_TRUE(pipeline::key_frame_steps(0, 5).empty());
}

TEST(ReportPipeline, MomentsAreLaneChangeHardestBrakingClosestApproachAndEnd) {
  record::RunRecord run;
  run.scenario.road.lanes = 3;
  run.scenario.road.lane_width_m = 2.5;
  for (int k = 0; k < 6; ++k) {
    record::StepRecord step;
    step.step = k;
    record::VehicleRecord h, m;
    h.spec.id = "H1";
    h.spec.kind = record::VehicleKind::kHdv;
    h.state.y = k >= 1 ? 4.0 : 1.25;  // an HDV's lane change is not a moment
    m.spec.id = "M2";
    m.spec.kind = record::VehicleKind::kMev;
    m.state.y = k >= 2 ? 3.0 : 1.25;  // lane 0 -> 1 at step 2
    m.state.accel = k == 4 ? -7.5 : -1.0;
    step.vehicles = {h, m};
    run.steps.push_back(step);
  }
  reports::RunMetrics metrics;
  metrics.min_separation.step = 3;
  using M = std::vector<std::pair<std::string, int>>;
  EXPECT_EQ(pipeline::moment_steps(run, metrics), (M{{"M2 changes lane", 2},
                                                     {"M2 brakes hardest (-7.5 m/s\u00b2)", 4},
                                                     {"closest approach", 3},
                                                     {"end", 5}}));
  metrics.min_separation.step = 4;  // a step once
  EXPECT_EQ(pipeline::moment_steps(run, metrics),
            (M{{"M2 changes lane", 2}, {"M2 brakes hardest (-7.5 m/s\u00b2)", 4}, {"end", 5}}));
  for (auto& s : run.steps) s.vehicles[1].state = {};  // in its lane, gentle
  metrics.min_separation.step = -1;                    // no pair
  EXPECT_EQ(pipeline::moment_steps(run, metrics), (M{{"end", 5}}));
}

TEST(ReportPipeline, SuiteSkipsWeightsAndSorts) {
  const fs::path dir = fresh_dir("suite");
  std::ofstream(dir / "weights.toml") << "";
  std::ofstream(dir / "b.toml") << "";
  std::ofstream(dir / "a.toml") << "";
  std::ofstream(dir / "notes.txt") << "";
  EXPECT_EQ(pipeline::suite_scenarios(dir),
            (std::vector<fs::path>{dir / "a.toml", dir / "b.toml"}));
  EXPECT_THROW(pipeline::suite_scenarios(dir / "missing"), InputError);
  fs::remove_all(dir);
}

TEST(ReportPipeline, EveryLinkedFileExistsAndScenarioTextIsEscaped) {
  const fs::path dir = fresh_dir("links");
  const auto scenario = write_scenario(dir, "xss", "<script>alert(1)</script>", "Fig. 1");
  const fs::path out = dir / "out";
  const auto result = pipeline::run_report(small_options(out, {scenario}, 1));
  ASSERT_EQ(result.use_cases.size(), 1u);
  EXPECT_EQ(result.index, out / "index.html");
  const auto& page = result.use_cases[0].page;
  EXPECT_EQ(page.page, "xss.html");
  // The page names the scenario by folder and file, never by a machine's absolute path.
  EXPECT_EQ(page.scenario_file, dir.filename().string() + "/xss.toml");
  EXPECT_EQ(page.key_frames.size(), 3u);
  EXPECT_EQ(page.plots.size(), 8u);
  // Not one of the paper's figure scenarios (render::paper_figure_for): no figure.png.
  EXPECT_TRUE(page.figure_image.empty());
  EXPECT_NEAR(page.duration_s, 11 / 25.0, 1e-9);  // step 0 plus 10 updates, one frame each
  EXPECT_NE(result.use_cases[0].outcome_line.find("xss:"), std::string::npos);

  std::set<std::string> pages{"index.html"};
  for (const auto& link : linked_files(slurp(out / "index.html"))) {
    if (link.size() > 5 && link.substr(link.size() - 5) == ".html") pages.insert(link);
  }
  EXPECT_EQ(pages.size(), 2u);
  int checked = 0;
  for (const auto& p : pages) {
    const std::string html = slurp(out / p);
    ASSERT_FALSE(html.empty()) << p;
    // Every page ends with the inline scripts of its sortable tables and image
    // comparisons; a use-case page also has its step scrubber: the data and the inline
    // script (reports/src/scrubber_js.hpp).
    std::size_t scripts = 0;
    for (auto at = html.find("<script"); at != std::string::npos; at = html.find("<script", at + 1))
      ++scripts;
    EXPECT_EQ(scripts, p == "index.html" ? 2u : 4u) << p;
    EXPECT_EQ(html.find("://"), std::string::npos) << p;  // no remote or absolute URLs
    for (const auto& link : linked_files(html)) {
      EXPECT_FALSE(fs::path(link).is_absolute()) << link;
      EXPECT_TRUE(fs::is_regular_file(out / link)) << p << " links to missing " << link;
      EXPECT_GT(fs::file_size(out / link), 0u) << link;
      ++checked;
    }
  }
  EXPECT_GE(checked,
            1 + 1 + 1 + 1 + 3 + 6 + 1);  // page, thumb, run.json, video, keys, plots, figure
  EXPECT_NE(slurp(out / "xss.html").find("&lt;script&gt;alert(1)&lt;/script&gt;"),
            std::string::npos);
  // The run record was written and reads back.
  EXPECT_EQ(record::read_run(out / "xss" / "run.json").steps.size(), 11u);
  // The non-cooperative run beside it: its outcome, video and record.
  ASSERT_TRUE(page.non_cooperative.has_value());
  EXPECT_EQ(page.non_cooperative->video_mp4, "xss/video-nc.mp4");
  EXPECT_GT(fs::file_size(out / "xss" / "video-nc.mp4"), 0u);
  const record::RunRecord non_cooperative = record::read_run(out / "xss" / "run-nc.json");
  for (const auto& v : non_cooperative.steps.front().vehicles) {
    if (v.spec.kind == record::VehicleKind::kMev) {
      EXPECT_FALSE(v.spec.cooperating()) << v.spec.id;
    }
  }
  EXPECT_FALSE(page.moments.empty());
  EXPECT_EQ(page.moments.back().frame.step, 10);  // the end (maybe also the closest approach)
  fs::remove_all(dir);
}

// The scenario's [[expect]] criteria on the DVP run, as `dvp check` measures them.
TEST(ReportPipeline, UseCasePageListsTheAcceptanceCriteria) {
  const fs::path dir = fresh_dir("criteria");
  const fs::path scenario = write_scenario(dir, "crit", "Criteria", "");
  std::ofstream(scenario, std::ios::app)
      << "\n[[expect]]\nkind = \"trajectory\"\npaper = \"<b>neither deviates</b>\"\n"
         "vehicle = \"M1\"\nstep = 0\nof = \"planned\"\nmeasure = \"abs_dy\"\nmax = 0.3\n"
         "\n[[expect]]\nkind = \"trajectory\"\npaper = \"none\"\nvehicle = \"M2\"\nstep = 0\n"
         "of = \"planned\"\n"
         "measure = \"abs_dy\"\nmax = -1.0\n";
  const auto result = pipeline::run_report(small_options(dir / "out", {scenario}, 1));
  const auto& criteria = result.use_cases.at(0).page.criteria;
  ASSERT_EQ(criteria.size(), 2u);
  EXPECT_TRUE(criteria[0].pass);
  EXPECT_EQ(criteria[0].paper, "<b>neither deviates</b>");
  EXPECT_FALSE(criteria[1].pass);  // |dy| is never below -1
  const std::string html = slurp(dir / "out" / "crit.html");
  EXPECT_NE(html.find("<a href=\"#criteria\">1 of 2 pass</a>"), std::string::npos);
  EXPECT_NE(html.find("&lt;b&gt;neither deviates&lt;/b&gt;"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ReportPipeline, JobsDoNotChangeTheOutput) {
  const fs::path dir = fresh_dir("jobs");
  const std::vector<fs::path> scenarios{write_scenario(dir, "one", "First", ""),
                                        write_scenario(dir, "two", "Second", "Fig. 2")};
  pipeline::run_report(small_options(dir / "j1", scenarios, 1));
  std::vector<pipeline::ProgressEvent> events;
  pipeline::run_report(small_options(dir / "j2", scenarios, 2),
                       [&](const pipeline::ProgressEvent& e) { events.push_back(e); });
  const auto a = tree(dir / "j1");
  const auto b = tree(dir / "j2");
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(bytes == b.at(name)) << name << " differs between --jobs 1 and --jobs 2";
  }
  // Progress: each use-case starts with "simulate" and ends with "done" at 1.0.
  int done = 0;
  for (const auto& e : events) {
    EXPECT_EQ(e.total, 2);
    EXPECT_GE(e.fraction, 0.0);
    EXPECT_LE(e.fraction, 1.0);
    done += e.stage == "done" ? 1 : 0;
  }
  EXPECT_EQ(done, 2);
  fs::remove_all(dir);
}

TEST(ReportPipeline, FixedViewGivesTheSamePixels) {
  const fs::path dir = fresh_dir("view");
  const record::RunRecord run =
      sim::simulate(record::load_scenario(write_scenario(dir, "v", "V", "")));
  render::FrameOptions frame;
  frame.width_px = 320;
  frame.height_px = 120;
  const render::FrameOptions fixed = render::with_fixed_view(run, frame);
  ASSERT_TRUE(fixed.view.has_value());
  for (const int s : {0, 5, 10})
    EXPECT_TRUE(render::render_frame(run, s, frame) == render::render_frame(run, s, fixed));
  fs::remove_all(dir);
}

TEST(ReportPipeline, NonCooperativeVideoHasTheMainFrameAndCameraAtAFasterPreset) {
  const fs::path dir = fresh_dir("nc-video");
  const fs::path file = write_scenario(dir, "nc", "NC", "");
  pipeline::ReportOptions options;
  const record::Scenario nc = record::load_scenario(file, pipeline::non_cooperative_load(options));
  for (const auto& v : nc.vehicles) {
    if (v.spec.kind == record::VehicleKind::kMev) {
      EXPECT_EQ(v.spec.mode, record::Mode::kNonCooperative) << v.spec.id;
    }
  }
  const record::RunRecord run = sim::simulate(record::load_scenario(file, options.load));
  const pipeline::PageVideo main = pipeline::main_video(run, options);
  EXPECT_EQ(main.frame.width_px, 1280);
  EXPECT_EQ(main.video.preset, "medium");
  // Side by side, the two show the same road window at the same size, title and HUD.
  const pipeline::PageVideo second = pipeline::non_cooperative_video(run, options);
  EXPECT_EQ(second.frame.width_px, main.frame.width_px);
  EXPECT_EQ(second.frame.height_px, main.frame.height_px);
  EXPECT_EQ(second.frame.show_title, main.frame.show_title);
  EXPECT_EQ(second.frame.hud, main.frame.hud);
  EXPECT_EQ(second.shot.width_px, main.shot.width_px);
  EXPECT_EQ(second.shot.height_px, main.shot.height_px);
  EXPECT_FALSE(main.shot.views.empty());
  EXPECT_TRUE(second.shot.views == main.shot.views);
  EXPECT_EQ(second.video.preset, "veryfast");
  options.video.preset = "ultrafast";  // a faster preset asked for is kept
  EXPECT_EQ(pipeline::non_cooperative_video(run, options).video.preset, "ultrafast");
  fs::remove_all(dir);
}

TEST(ReportPipeline, BadScenarioIsInputErrorBeforeAnyWork) {
  const fs::path dir = fresh_dir("bad");
  const fs::path good = write_scenario(dir, "good", "Good", "");
  const fs::path bad = dir / "bad.toml";
  std::ofstream(bad) << "name = \n";
  EXPECT_THROW(pipeline::run_report(small_options(dir / "out", {good, bad}, 1)), InputError);
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

namespace {

// The use-cases a report reused, by scenario name.
std::set<std::string> reused_in(const pipeline::ReportOptions& options) {
  std::set<std::string> reused;
  pipeline::run_report(options, [&](const pipeline::ProgressEvent& e) {
    if (e.stage == pipeline::kReused) reused.insert(e.item);
  });
  return reused;
}

}  // namespace

// A second report with nothing changed reuses every use-case and writes the same files; a
// changed scenario, a deleted asset or an edited page is made anew, alone; --fresh makes
// everything anew.
TEST(ReportPipeline, ReusesOnlyWhatDidNotChange) {
  const fs::path dir = fresh_dir("reuse");
  const fs::path one = write_scenario(dir, "one", "First", "");
  const std::vector<fs::path> scenarios{one, write_scenario(dir, "two", "Second", "Fig. 2")};
  const pipeline::ReportOptions options = small_options(dir / "out", scenarios, 2);
  EXPECT_TRUE(reused_in(options).empty());
  const auto first = tree(dir / "out");
  const auto result = pipeline::run_report(options);
  for (const auto& u : result.use_cases) EXPECT_TRUE(u.reused) << u.outcome_line;
  EXPECT_EQ(tree(dir / "out"), first);
  EXPECT_EQ(reused_in(options), (std::set<std::string>{"one", "two"}));

  // The scenario's text changes what it runs: only it is made anew.
  std::string text = slurp(one);
  text.replace(text.find("speed = 15.0"), 12, "speed = 14.0");
  std::ofstream(one) << text;
  EXPECT_EQ(reused_in(options), (std::set<std::string>{"two"}));
  EXPECT_NE(tree(dir / "out").at("one/run.json"), first.at("one/run.json"));
  EXPECT_EQ(reused_in(options), (std::set<std::string>{"one", "two"}));

  // A folder or page no longer as the report left it.
  fs::remove(dir / "out" / "two" / "run.json");
  EXPECT_EQ(reused_in(options), (std::set<std::string>{"one"}));
  std::ofstream(dir / "out" / "one.html", std::ios::app) << "<!-- edited -->";
  EXPECT_EQ(reused_in(options), (std::set<std::string>{"two"}));
  EXPECT_TRUE(fs::exists(dir / "out" / "two" / "run.json"));

  // Another option is another key; and --fresh reuses nothing.
  pipeline::ReportOptions other = options;
  other.key_frames = 2;
  EXPECT_TRUE(reused_in(other).empty());
  other.reuse = false;
  EXPECT_TRUE(reused_in(other).empty());
  fs::remove_all(dir);
}
