#pragma once
// The report's HTML pages: index.html (one row per use-case plus run totals) and one
// page per use-case. Pages are self-contained: inline CSS, no fonts or remote resources,
// relative links only, so they open from file:// on an offline machine; the scripts are
// inline: the use-case page's step scrubber (scrubber_js.hpp), which reads only data
// embedded in the page, and every page's sortable tables (table_sort_js.hpp).
// Every text that comes from a scenario goes through html_escape().
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dvp/base/html_escape.hpp"
#include "dvp/golden/check.hpp"
#include "dvp/golden/manifest.hpp"
#include "dvp/reports/metrics.hpp"
#include "dvp/reports/plot.hpp"

namespace dvp::reports {

// The one HTML escape (base/html_escape.hpp) of every page the project writes.
using dvp::html_escape;

// DIR/golden.html for `dvp golden check -o DIR`: a table of every case (mismatched
// count, tolerance, pass or fail), then baseline | actual | diff of each case that did
// not pass, with the command that would re-bless it.
void write_golden_page(const golden::CheckReport& report, const golden::Manifest& manifest,
                       const std::filesystem::path& dir);

// A file-name-safe form of a scenario name: [A-Za-z0-9._-] kept, anything else '_',
// never empty, never starting with '.'.
std::string file_stem_for(std::string_view name);

struct GoldenFrame {
  std::string label;    // "cairo step 40"
  std::string message;  // why it failed (empty on pass)
  int step = 0;
  bool pass = true;
  std::int64_t mismatched = 0;
  std::int64_t budget = 0;
  std::string baseline;  // relative paths from the report folder; empty when none
  std::string actual;
  std::string diff;
};

struct KeyFrame {
  int step = 0;
  double t_s = 0.0;
  std::string image;  // relative path
};

// The same scenario run with every MEV non-cooperative (IV.A), beside the DVP run.
struct Comparison {
  RunMetrics metrics;
  std::string video_mp4;  // relative path
  double duration_s = 0.0;
  std::string run_json;  // its record, relative path; empty: none written
};

// A key frame of the index's overview strip: a moment that matters.
struct Moment {
  std::string what;  // "first plan change", "closest approach", "end"
  KeyFrame frame;
};

struct PlotLink {
  std::string title;
  std::string image;  // relative path to the SVG
  // Its data window (plot_window), where the page draws the scrubbed step's cursor; an
  // x range in seconds of the run. None: no cursor.
  std::optional<PlotWindow> window;
  // Each series' value at every step (legend label, one value per step; NaN: none), what
  // the page shows under the pointer; series not sampled at every step are left out.
  std::vector<std::pair<std::string, std::vector<double>>> values;
};

// One of the scenario's acceptance criteria ([[expect]]) measured on the run, as
// `dvp check` reports it (record::CriterionResult, filled by the pipeline).
struct CriterionRow {
  std::string description;  // "step 1: M1 desired dy (m) >= 1"
  double measured = 0.0;    // NaN: nothing could be measured (detail says why)
  bool pass = false;
  std::string detail;
  std::string paper;  // the paper's statement it checks
  std::string open;   // a known deviation, expected to fail
};

// Everything a use-case contributes to the pages; paths are relative to the report
// folder (index.html's folder) with '/' separators.
struct UseCasePage {
  std::string name;
  std::string title;
  std::string figure;         // "Fig. 4" or empty
  std::string scenario_file;  // "scenarios/fig4_five_mevs.toml"
  // A sweep's run: its variant and that variant's overrides ("noncoop: mevs.cooperative=false"),
  // in the title and under it, so a run and its twin in another variant are told apart.
  std::string variant;
  std::string back_label = "all use-cases";  // the link to index.html
  RunMetrics metrics;
  double duration_s = 0.0;  // video duration
  std::string page;         // "fig4.html"
  std::string run_json;
  std::string video_mp4;
  std::string video_webm;  // optional second <source>
  std::string thumbnail;
  std::string figure_image;  // optional multi-panel reproduction of the paper figure
  std::vector<KeyFrame> key_frames;
  std::vector<Moment> moments;  // the index's overview strip
  std::vector<PlotLink> plots;
  // The step scrubber: step_data_json(run) (empty: no scrubber) and the video's frame
  // rate (step k is shown at (k + 0.5) / fps s).
  std::string step_data;
  int fps = 25;
  std::optional<Comparison> non_cooperative;
  // The scenario's acceptance criteria on the DVP run, in file order; empty: it has none.
  std::vector<CriterionRow> criteria;
  // The worst verdict of its golden frames (kMissing: no baseline); none: not checked.
  std::optional<golden::CaseStatus> golden;
  std::string golden_note;
  std::vector<GoldenFrame> golden_frames;
};

struct StageTime {
  std::string stage;
  double seconds = 0.0;  // summed over use-cases
};

struct ReportTotals {
  std::vector<StageTime> stages;
  double wall_s = 0.0;
  int jobs = 1;
  std::vector<std::pair<std::string, std::string>> versions;  // library, version
};

// What one use-case gives index.html: its row of the table, its row of the moments strip,
// and what the summary line counts. Plain text, so a report that reuses a use-case's
// folder (pipeline/src/report_cache.hpp) keeps it without the whole page.
struct IndexEntry {
  std::string row;
  std::string moments;
  bool has_moments = false;
  int collisions = 0;
  int lane_changes = 0;
  bool golden_failed = false;
};
IndexEntry index_entry(const UseCasePage& use_case);

// The run-totals table sits between "<!-- timing:begin -->" and "<!-- timing:end -->":
// it is the only part of the output that differs between two runs of the same input.
std::string index_html(const std::vector<IndexEntry>& use_cases, const ReportTotals& totals);
std::string index_html(const std::vector<UseCasePage>& use_cases, const ReportTotals& totals);
std::string use_case_html(const UseCasePage& use_case);

}  // namespace dvp::reports
