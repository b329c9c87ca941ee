// index.html and the per-use-case pages. One escape function for all scenario text.
#include <fmt/format.h>

#include <cmath>

#include "dvp/reports/html.hpp"
#include "page_chrome.hpp"
#include "scrubber_js.hpp"

namespace dvp::reports {
namespace {

std::string num(double v, int decimals = 2) {
  if (!std::isfinite(v)) return "&ndash;";
  return fmt::format("{:.{}f}", v, decimals);
}

// golden's own verdict (golden::CaseStatus), worst of the use-case's frames.
std::string golden_cell(const std::optional<golden::CaseStatus>& s) {
  if (!s) return "<span class=\"none\">not checked</span>";
  switch (*s) {
    case golden::CaseStatus::kPass:
      return "<span class=\"pass\">pass</span>";
    case golden::CaseStatus::kMissing:
      return "<span class=\"none\">no baseline</span>";
    case golden::CaseStatus::kFail:
    case golden::CaseStatus::kError:
      break;
  }
  return fmt::format("<span class=\"fail\">{}</span>", golden::to_string(*s));
}

std::string speeds_kept(const RunMetrics& m) {
  std::string out;
  for (const auto& o : m.mev) {
    if (!out.empty()) out += "<br>";
    out += fmt::format("{}&nbsp;{}", html_escape(o.id),
                       o.speed_kept ? num(*o.speed_kept) : std::string("&ndash;"));
  }
  return out.empty() ? "&ndash;" : out;
}

std::string collisions_cell(const RunMetrics& m) {
  if (m.collisions == 0) return "0";
  return fmt::format("<span class=\"fail\">{}</span> (cost {})", m.collisions,
                     num(m.collision_cost, 1));
}

std::string min_gap_cell(const RunMetrics& m) {
  if (!std::isfinite(m.min_separation.gap_m)) return "&ndash;";
  return fmt::format("{}&nbsp;m<br><span class=\"meta\">{}&ndash;{}, step {}</span>",
                     num(m.min_separation.gap_m), html_escape(m.min_separation.a),
                     html_escape(m.min_separation.b), m.min_separation.step);
}

// Criticality (criticality.hpp): the run's smallest TTC and THW to the vehicle ahead in
// the same lane, and the time below the TTC threshold, then each MEV's.
std::string criticality_cell(const RunMetrics& m) {
  const auto s = [](const std::optional<double>& v) {
    return v ? fmt::format("{}&nbsp;s", num(*v)) : "&ndash;";
  };
  std::string out = fmt::format("{} / {}<br><span class=\"meta\">below {}&nbsp;s for {}&nbsp;s",
                                s(m.criticality.min_ttc_s), s(m.criticality.min_thw_s),
                                num(kTtcThresholdS), num(m.criticality.ttc_below_s));
  for (const auto& o : m.mev)
    out += fmt::format("<br>{}: {} / {}", html_escape(o.id), s(o.criticality.min_ttc_s),
                       s(o.criticality.min_thw_s));
  return out + "</span>";
}

std::string non_cooperative_cell(const UseCasePage& u) {
  if (!u.non_cooperative) return "&ndash;";
  const RunMetrics& m = u.non_cooperative->metrics;
  return fmt::format("collisions {}<br><span class=\"meta\">score {}</span>", collisions_cell(m),
                     num(m.score));
}

// The outcome rows of one run, as (heading, cell).
std::vector<std::pair<std::string, std::string>> outcome_rows(const RunMetrics& m) {
  std::vector<std::pair<std::string, std::string>> rows{
      {"MEVs / HDVs", fmt::format("{} / {}", m.mevs, m.hdvs)},
      {"collisions", collisions_cell(m)},
      {"minimum separation", min_gap_cell(m)},
      {"speed kept", speeds_kept(m)},
      {"lane changes", fmt::format("{}", m.lane_changes)},
      {"minimum TTC / THW", criticality_cell(m)},
      {"halting cost", num(m.halting_cost)},
      {"score", num(m.score)}};
  // Only where the V2V link lost something (the paper's link loses nothing).
  if (m.lost_messages > 0) {
    rows.emplace_back("V2V messages lost", fmt::format("{} of {}", m.lost_messages, m.messages));
  }
  return rows;
}

// `controls`: the browser's own; the scrubber drives the main video, whose controls
// would cover the HUD band at the bottom of the frame.
std::string video_element(const std::string& id, const std::string& mp4, const std::string& webm,
                          double duration_s, bool controls) {
  std::string h = fmt::format(
      "<video id=\"{}\" class=\"scrub\"{} muted preload=\"auto\" data-duration=\"{:.3f}\">\n", id,
      controls ? " controls" : "", duration_s);
  h += fmt::format("<source src=\"{}\" type=\"video/mp4\">\n", html_escape(mp4));
  if (!webm.empty())
    h += fmt::format("<source src=\"{}\" type=\"video/webm\">\n", html_escape(webm));
  h += fmt::format("<a href=\"{}\">Download the video</a>\n</video>\n", html_escape(mp4));
  return h;
}

// The slider, its buttons and the data they read; the script itself goes at the end of
// the page, after every video it drives (scrubber_js.hpp), and the table it fills is
// step_table's.
std::string scrubber(const UseCasePage& u) {
  std::string h = fmt::format(
      "<div class=\"scrubber\"><button id=\"scrub-play\" type=\"button\">play</button>\n"
      "<input id=\"scrub\" type=\"range\" min=\"0\" max=\"{}\" value=\"0\" step=\"1\" "
      "data-fps=\"{}\" "
      "aria-label=\"step\">\n<span id=\"scrub-label\">step 0</span></div>\n",
      std::max(0, u.metrics.steps - 1), u.fps);
  h += "<p class=\"meta\">Drag the slider or use the arrow keys (space plays); every video on "
       "this page follows. At the step: the " +
       std::string(u.non_cooperative ? "DVP run's" : "run's") +
       " vehicles (plan = desire: every point within 5 cm, drawn as circles only).</p>\n";
  h += "<script id=\"step-data\" type=\"application/json\">" + u.step_data + "</script>\n";
  return h;
}

// The vehicles' state at the slider's step, filled by the scrubber's script.
std::string step_table() {
  return "<table id=\"step-table\"><thead><tr><th>vehicle</th><th>x [m]</th><th>y "
         "[m]</th><th>speed<br>[m/s]</th><th>accel.<br>[m/s&sup2;]</th><th>planned<br>cost</th>"
         "<th>desired<br>cost</th><th>K</th><th>plan =<br>desire</th><th>collided</th></tr></thead>"
         "<tbody></tbody></table>\n";
}

// "pass" / "FAIL", or for a known deviation "open" while it fails as expected and
// "FIXED" once it holds, as `dvp check` prints them.
std::string criterion_status(const CriterionRow& c) {
  if (c.open.empty())
    return c.pass ? "<span class=\"pass\">pass</span>" : "<span class=\"fail\">FAIL</span>";
  return c.pass ? "<span class=\"fail\">FIXED</span>" : "<span class=\"none\">open</span>";
}

// The acceptance criteria as a sortable table, as CARLA ScenarioRunner lists its criteria.
std::string criteria_table(const std::vector<CriterionRow>& criteria) {
  int passed = 0;
  for (const auto& c : criteria) passed += c.pass ? 1 : 0;
  std::string h = fmt::format(
      "<h2>Acceptance criteria</h2>\n<p class=\"meta\">The scenario's [[expect]] criteria on "
      "the DVP run, as <code>dvp check</code> measures them: {} of {} pass.</p>\n"
      "<table id=\"criteria\" class=\"sortable\"><thead><tr><th>result</th><th>criterion</th>"
      "<th>measured</th><th>paper</th></tr></thead><tbody>\n",
      passed, criteria.size());
  for (const auto& c : criteria) {
    std::string measured = num(c.measured, 3);
    if (!c.detail.empty())
      measured += "<br><span class=\"meta\">" + html_escape(c.detail) + "</span>";
    std::string paper = c.paper.empty() ? std::string("&ndash;") : html_escape(c.paper);
    if (!c.open.empty())
      paper += "<br><span class=\"meta\">known deviation: " + html_escape(c.open) + "</span>";
    h += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"num\">{}</td><td>{}</td></tr>\n",
                     criterion_status(c), html_escape(c.description), measured, paper);
  }
  return h + "</tbody></table>\n";
}

// A label as the inside of a JSON string (the attribute it lands in is escaped after).
std::string json_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      out += fmt::format("\\u{:04x}", u);
    } else {
      out += c;
    }
  }
  return out;
}

// A plot and, over its data window, the scrubbed step's cursor: placed in percent of
// the picture, so it stays on the step at any width the page shows the plot at.
std::string plot_figure(const PlotLink& p, bool cursor) {
  const std::string img =
      fmt::format("<img src=\"{}\" alt=\"{}\">", html_escape(p.image), html_escape(p.title));
  if (!cursor || !p.window || p.window->image_width_px <= 0 || p.window->image_height_px <= 0 ||
      !(p.window->x1 > p.window->x0))
    return "<figure class=\"plot\">" + img + "</figure>\n";
  const PlotWindow& w = *p.window;
  const double wide = w.image_width_px, high = w.image_height_px;
  // [["M1",[14.2,14.1,null,...]],...] at 4 significant digits: enough to read, and short.
  std::string values = "[";
  for (const auto& [label, ys] : p.values) {
    if (values.size() > 1) values += ',';
    values += "[\"" + json_text(label) + "\",[";
    for (std::size_t k = 0; k < ys.size(); ++k) {
      if (k > 0) values += ',';
      values += std::isfinite(ys[k]) ? fmt::format("{:.4g}", ys[k]) : "null";
    }
    values += "]]";
  }
  values += "]";
  return fmt::format(
      "<figure class=\"plot\" data-x0=\"{:.6g}\" data-x1=\"{:.6g}\" data-left=\"{:.4f}\" "
      "data-width=\"{:.4f}\" data-values=\"{}\">{}<div class=\"cursor\" "
      "style=\"top:{:.4f}%;height:{:.4f}%\"></div><span class=\"hover\"></span></figure>\n",
      w.x0, w.x1, 100 * w.left_px / wide, 100 * w.width_px / wide, html_escape(values), img,
      100 * w.top_px / high, 100 * w.height_px / high);
}

}  // namespace

std::string file_stem_for(std::string_view name) {
  std::string out;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    out += ok ? c : '_';
  }
  if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
  return out;
}

namespace {

// One row of the index's table per use-case.
// One row of the use-case table.
std::string use_case_row(const UseCasePage& u) {
  const auto& m = u.metrics;
  return fmt::format(
      "<tr><td><a href=\"{page}\"><img class=\"thumb\" src=\"{thumb}\" alt=\"{name} "
      "thumbnail\"></a></td>"
      "<td><a href=\"{page}\">{name}</a></td><td>{title}</td><td>{figure}</td>"
      "<td class=\"num\">{mevs}</td><td class=\"num\">{hdvs}</td><td class=\"num\">{coll}</td>"
      "<td class=\"num\"{nc_key}>{nc}</td>"
      "<td class=\"num\">{gap}</td><td class=\"num\">{kept}</td><td class=\"num\">{lanes}</td>"
      "<td class=\"num\">{halt}</td><td class=\"num\">{score}</td><td>{golden}</td></tr>\n",
      fmt::arg("page", html_escape(u.page)), fmt::arg("thumb", html_escape(u.thumbnail)),
      fmt::arg("name", html_escape(u.name)), fmt::arg("title", html_escape(u.title)),
      fmt::arg("figure", u.figure.empty() ? std::string("&ndash;") : html_escape(u.figure)),
      fmt::arg("mevs", m.mevs), fmt::arg("hdvs", m.hdvs), fmt::arg("coll", collisions_cell(m)),
      fmt::arg("nc", non_cooperative_cell(u)),
      // Sorted by the non-cooperative run's collisions, not by the cell's first word.
      fmt::arg("nc_key", u.non_cooperative ? fmt::format(" data-sort=\"{}\"",
                                                         u.non_cooperative->metrics.collisions)
                                           : std::string()),
      fmt::arg("gap", min_gap_cell(m)), fmt::arg("kept", speeds_kept(m)),
      fmt::arg("lanes", m.lane_changes), fmt::arg("halt", num(m.halting_cost)),
      fmt::arg("score", num(m.score)), fmt::arg("golden", golden_cell(u.golden)));
}

// One row of the overview strip: the use-case's moments.
std::string moments_row(const UseCasePage& u) {
  std::string h = fmt::format("<tr><th><a href=\"{}\">{}</a></th><td><div class=\"strip\">\n",
                              html_escape(u.page), html_escape(u.name));
  for (const auto& mo : u.moments) {
    h += fmt::format(
        "<figure><a href=\"{}\"><img class=\"moment\" src=\"{}\" alt=\"{} "
        "{}\"></a><figcaption>{}: step {}, "
        "t = {:.2f} s</figcaption></figure>\n",
        html_escape(u.page), html_escape(mo.frame.image), html_escape(u.name), html_escape(mo.what),
        html_escape(mo.what), mo.frame.step, mo.frame.t_s);
  }
  return h + "</div></td></tr>\n";
}

// The overview strip of each use-case's moments, when any has one.
std::string moments_section(const std::vector<IndexEntry>& use_cases) {
  bool any_moments = false;
  for (const auto& u : use_cases) any_moments = any_moments || u.has_moments;
  if (!any_moments) return {};
  std::string h = "<h2>Moments that matter</h2>\n<table id=\"overview\"><tbody>\n";
  for (const auto& u : use_cases) h += u.moments;
  return h + "</tbody></table>\n";
}

// The run totals (between the timing markers) and the versions table.
std::string totals_section(const ReportTotals& totals) {
  std::string h;
  h += "<!-- timing:begin -->\n<h2>Run totals</h2>\n<table "
       "id=\"totals\">\n<thead><tr><th>stage</th><th>time (s, "
       "summed over use-cases)</th></tr></thead>\n<tbody>\n";
  for (const auto& s : totals.stages) {
    h += fmt::format("<tr><td>{}</td><td class=\"num\">{}</td></tr>\n", html_escape(s.stage),
                     num(s.seconds, 2));
  }
  h += fmt::format(
      "<tr><th>wall time ({} job{})</th><th class=\"num\">{}</th></tr>\n</tbody>\n</table>\n<!-- "
      "timing:end "
      "-->\n",
      totals.jobs, totals.jobs == 1 ? "" : "s", num(totals.wall_s, 2));
  h += "<h2>Versions</h2>\n<table id=\"versions\">\n<tbody>\n";
  for (const auto& [lib, version] : totals.versions) {
    h += fmt::format("<tr><td>{}</td><td>{}</td></tr>\n", html_escape(lib), html_escape(version));
  }
  h += "</tbody>\n</table>\n";
  return h;
}

// The page's title lines: back link, name and title, variant, scenario and record.
std::string use_case_header(const UseCasePage& u) {
  const auto& m = u.metrics;
  std::string h;
  h += fmt::format("<p><a href=\"index.html\">&larr; {}</a></p>\n", html_escape(u.back_label));
  h += fmt::format("<h1>{}: {}</h1>\n", html_escape(u.name), html_escape(u.title));
  if (!u.variant.empty())
    h += fmt::format("<p class=\"variant\">variant {}</p>\n", html_escape(u.variant));
  h += fmt::format(
      "<p class=\"meta\">{}scenario <code>{}</code>, {} steps, record <a "
      "href=\"{}\">run.json</a></p>\n",
      u.figure.empty() ? std::string() : "reproduces " + html_escape(u.figure) + "; ",
      html_escape(u.scenario_file), m.steps, html_escape(u.run_json));
  return h;
}

// The run's outcome, beside the non-cooperative run's when there is one.
std::string outcome_section(const UseCasePage& u) {
  std::string h;
  const auto& m = u.metrics;
  const std::optional<Comparison>& nc = u.non_cooperative;
  h += "<section>\n<h3>Outcome</h3>\n<table id=\"outcome\">";
  if (nc)
    h += "<thead><tr><th></th><th>DVP<br>(as the scenario says)</th><th>every MEV<br>"
         "non-cooperative</th></tr></thead>";
  h += "<tbody>\n";
  const auto rows = outcome_rows(m);
  const auto nc_rows = nc ? outcome_rows(nc->metrics) : decltype(rows){};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    h += fmt::format("<tr><th>{}</th><td>{}</td>{}</tr>\n", rows[i].first, rows[i].second,
                     nc ? "<td>" + nc_rows[i].second + "</td>" : std::string());
  }
  if (!u.criteria.empty()) {
    int passed = 0;
    for (const auto& c : u.criteria) passed += c.pass ? 1 : 0;
    h += fmt::format(
        "<tr><th>acceptance criteria</th><td><a href=\"#criteria\">{} of {} pass</a></td>{}</tr>\n",
        passed, u.criteria.size(), nc ? "<td>&ndash;</td>" : "");
  }
  h += fmt::format("<tr><th>golden</th><td>{}{}</td>{}</tr>\n", golden_cell(u.golden),
                   u.golden_note.empty()
                       ? std::string()
                       : " <span class=\"meta\">" + html_escape(u.golden_note) + "</span>",
                   nc ? "<td>&ndash;</td>" : "");
  h += "</tbody></table>\n</section>\n";
  return h;
}

std::string mev_table(const RunMetrics& m) {
  std::string h;
  h += "<h2>MEVs</h2>\n<table id=\"mevs\" class=\"sortable\"><thead><tr><th>MEV</th><th>initial "
       "speed</th><th>final "
       "speed</th><th>speed kept</th>"
       "<th>lane start &rarr; end</th><th>collided</th></tr></thead><tbody>\n";
  for (const auto& o : m.mev) {
    h += fmt::format(
        "<tr><td>{}</td><td class=\"num\">{}&nbsp;m/s</td><td class=\"num\">{}&nbsp;m/s</td><td "
        "class=\"num\">{}</td>"
        "<td class=\"num\">{} &rarr; {}</td><td>{}</td></tr>\n",
        html_escape(o.id), num(o.initial_speed), num(o.final_speed),
        o.speed_kept ? num(*o.speed_kept) : std::string("&ndash;"), o.start_lane, o.end_lane,
        o.collided ? "<span class=\"fail\">yes</span>" : "no");
  }
  h += "</tbody></table>\n";
  return h;
}

// The DVP and the non-cooperative videos side by side.
std::string side_by_side_section(const UseCasePage& u, const Comparison& nc) {
  std::string h;
  h += "<h2>Cooperation side by side</h2>\n<div class=\"side\">\n<figure>";
  // The slider drives both; without it, the browser's own controls (which cover the
  // bottom rows: the x axis and the HUD) are the only way to move them.
  const bool controls = u.step_data.empty();
  h += video_element("video-dvp", u.video_mp4, u.video_webm, u.duration_s, controls);
  h += "<figcaption>DVP: the scenario as written</figcaption></figure>\n<figure>";
  h += video_element("video-nc", nc.video_mp4, "", nc.duration_s, controls);
  h += "<figcaption>every MEV non-cooperative (IV.A): no broadcasts, others predicted as HDVs";
  if (!nc.run_json.empty())
    h += fmt::format("; record <a href=\"{}\">run-nc.json</a>", html_escape(nc.run_json));
  h += "</figcaption></figure>\n</div>\n";
  return h;
}

// The paper figure and the key frames.
std::string figure_section(const UseCasePage& u) {
  std::string h;
  if (!u.figure_image.empty()) {
    h += fmt::format(
        "<h2>Paper figure: {}</h2>\n<img class=\"figure\" src=\"{}\" alt=\"{} reproduction\">\n",
        html_escape(u.figure), html_escape(u.figure_image), html_escape(u.figure));
  }
  if (!u.key_frames.empty()) {
    h += "<h2>Key frames</h2>\n<div class=\"strip\">\n";
    for (const auto& k : u.key_frames) {
      h += fmt::format(
          "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"step {1}\"></a><figcaption>step {1}, t = "
          "{2:.2f} "
          "s</figcaption></figure>\n",
          html_escape(k.image), k.step, k.t_s);
    }
    h += "</div>\n";
  }
  return h;
}

std::string plots_section(const UseCasePage& u) {
  std::string h;
  if (!u.plots.empty()) {
    h += "<h2>Plots</h2>\n";
    if (!u.step_data.empty())
      h += "<p class=\"meta\">The red line is the slider's step; a click on a plot moves the "
           "slider there.</p>\n";
    h += "<div class=\"plots\">\n";
    for (const auto& p : u.plots) h += plot_figure(p, !u.step_data.empty());
    h += "</div>\n";
  }
  return h;
}

// Each checked frame's verdict; a failing one's baseline, actual and diff images.
std::string golden_section(const UseCasePage& u) {
  std::string h;
  if (!u.golden_frames.empty()) {
    h += "<h2>Golden images</h2>\n";
    for (const auto& g : u.golden_frames) {
      h += fmt::format(
          "<h3>{}: {} ({} mismatched pixels, budget {})</h3>\n",
          html_escape(g.label.empty() ? fmt::format("step {}", g.step) : g.label),
          g.pass ? "<span class=\"pass\">pass</span>" : "<span class=\"fail\">FAIL</span>",
          g.mismatched, g.budget);
      if (g.pass) continue;
      if (!g.message.empty())
        h += fmt::format("<p class=\"meta\">{}</p>\n", html_escape(g.message));
      h += "<div class=\"golden\">\n";
      for (const auto& [label, path] :
           {std::pair<const char*, const std::string&>{"baseline", g.baseline},
            {"actual", g.actual},
            {"diff", g.diff}}) {
        if (path.empty()) continue;
        h +=
            fmt::format("<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                        html_escape(path), label, label);
      }
      h += "</div>\n";
      if (!g.baseline.empty() && !g.actual.empty())
        h += image_compare(html_escape(g.baseline), html_escape(g.actual));
    }
  }
  return h;
}

}  // namespace

IndexEntry index_entry(const UseCasePage& u) {
  return {use_case_row(u),      moments_row(u),         !u.moments.empty(),
          u.metrics.collisions, u.metrics.lane_changes, u.golden == golden::CaseStatus::kFail};
}

std::string index_html(const std::vector<UseCasePage>& use_cases, const ReportTotals& totals) {
  std::vector<IndexEntry> entries;
  for (const auto& u : use_cases) entries.push_back(index_entry(u));
  return index_html(entries, totals);
}

std::string index_html(const std::vector<IndexEntry>& use_cases, const ReportTotals& totals) {
  std::string h = head("dvpsim report");
  int collided = 0, failed = 0;
  for (const auto& u : use_cases) {
    collided += u.collisions > 0 ? 1 : 0;
    failed += u.golden_failed ? 1 : 0;
  }
  h += "<h1>dvpsim report</h1>\n";
  h += fmt::format(
      "<p class=\"meta\">{} use-case{}; {} with collisions; {} golden failure{}.</p>\n",
      use_cases.size(), use_cases.size() == 1 ? "" : "s", collided, failed, failed == 1 ? "" : "s");
  h += "<table id=\"use-cases\" "
       "class=\"sortable\">\n<thead><tr><th>thumbnail</th><th>name</th><th>title</th><th>paper "
       "figure</th>"
       "<th>MEVs</th><th>HDVs</th><th>collisions</th><th>non-cooperative</th><th>minimum "
       "separation</th>"
       "<th>speed kept</th>"
       "<th>lane changes</th><th>halting "
       "cost</th><th>score</th><th>golden</th></tr></thead>\n<tbody>\n";
  for (const auto& u : use_cases) h += u.row;
  h += "</tbody>\n</table>\n";
  h += "<p class=\"meta\">Minimum separation is the smallest gap between vehicle rectangles (pairs "
       "with at least one "
       "MEV). Speed kept is final over initial speed per MEV. A lane change is an MEV whose lane "
       "(numbered from 0 at "
       "the lowest y) differs between the first and the last step. Non-cooperative: the same "
       "scenario with every MEV "
       "non-cooperative (IV.A).</p>\n";
  h += moments_section(use_cases);
  h += totals_section(totals);
  h += page_end();
  return h;
}

std::string use_case_html(const UseCasePage& u) {
  const auto& m = u.metrics;
  const std::string variant = u.variant.empty() ? std::string() : " \u2014 " + u.variant;
  std::string h = head(u.name + variant + " \u2014 dvpsim report");
  h += use_case_header(u);
  const std::optional<Comparison>& nc = u.non_cooperative;
  // The video and its slider come first: at 1440x900 both are on the first screen.
  h += "<h2>Step by step</h2>\n";
  h += video_element("video", u.video_mp4, u.video_webm, u.duration_s, u.step_data.empty());
  if (!u.step_data.empty()) h += scrubber(u);
  // The state at the step and the run's outcome side by side, so the first screen holds
  // the video, its slider and what came of the run.
  h += "<div class=\"beside\">\n";
  if (!u.step_data.empty())
    h += "<section>\n<h3>At the step</h3>\n" + step_table() + "</section>\n";
  h += outcome_section(u);
  h += "</div>\n";
  h += mev_table(m);
  if (!u.criteria.empty()) h += criteria_table(u.criteria);
  if (nc) h += side_by_side_section(u, *nc);
  h += figure_section(u);
  h += plots_section(u);
  h += golden_section(u);
  if (!u.step_data.empty()) h += std::string("<script>") + kScrubberJs + "</script>\n";
  h += page_end();
  return h;
}

}  // namespace dvp::reports
