// HTML pages: escaping and structure, on hand-made page data.
#include <gtest/gtest.h>

#include <limits>

#include "dvp/reports/html.hpp"

using namespace dvp::reports;

namespace {

UseCasePage hostile_page() {
  UseCasePage u;
  u.name = "<script>alert(1)</script>";
  u.title = "<script>alert(1)</script> & \"quotes\" 'too'";
  u.figure = "<b>Fig. 9</b>";
  u.scenario_file = "scenarios/<x>.toml";
  u.page = file_stem_for(u.name) + ".html";
  u.thumbnail = "t/thumb.png";
  u.video_mp4 = "t/video.mp4";
  u.run_json = "t/run.json";
  u.metrics.mevs = 1;
  u.metrics.mev.push_back({"<M1>", 10.0, 5.0, 0.5, 0, 1, false});
  u.metrics.min_separation = {1.5, 3, "<M1>", "H&1"};
  u.key_frames.push_back({0, 0.0, "t/key-00000.png"});
  u.plots.push_back({"<plot>", "t/plot-speed.svg", std::nullopt, {}});
  u.golden = dvp::golden::CaseStatus::kFail;
  u.golden_note = "<note>";
  u.golden_frames.push_back(
      {"cairo step 3", "<msg>", 3, false, 10, 0, "t/b.png", "t/a.png", "t/d.png"});
  return u;
}

}  // namespace

TEST(HtmlEscape, EscapesTheFiveSpecialCharacters) {
  EXPECT_EQ(html_escape("<a href=\"x\">'&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;");
  EXPECT_EQ(html_escape("plain text 1.5 m/s"), "plain text 1.5 m/s");
  EXPECT_EQ(html_escape(""), "");
}

TEST(HtmlEscape, WritesControlCharactersVisibly) {
  // XML 1.0 forbids most C0 characters; a newline or ESC in an id must show, not act.
  EXPECT_EQ(html_escape(std::string("A\nb\x1b[31m<\0>", 11)), "A\\nb\\x1b[31m&lt;\\x00&gt;");
}

TEST(HtmlEscape, FileStemsAreSafe) {
  EXPECT_EQ(file_stem_for("fig1_two-mevs.v2"), "fig1_two-mevs.v2");
  EXPECT_EQ(file_stem_for("<script>alert(1)</script>"), "_script_alert_1___script_");
  EXPECT_EQ(file_stem_for("../etc"), "_.._etc");
  EXPECT_EQ(file_stem_for(""), "_");
}

TEST(HtmlPages, ScenarioTextIsEscapedEverywhere) {
  const UseCasePage u = hostile_page();
  ReportTotals totals;
  totals.versions.push_back({"<lib>", "1.0"});
  for (const std::string& html : {index_html({u}, totals), use_case_html(u)}) {
    // The only scripts are the pages' own: inline, each an IIFE, no scenario text in them.
    const std::string own = "<script>\n(function () {";
    for (auto at = html.find("<script"); at != std::string::npos; at = html.find("<script", at + 1))
      EXPECT_EQ(html.compare(at, own.size(), own), 0) << html.substr(at, 60);
    EXPECT_EQ(html.find("<b>"), std::string::npos);
    EXPECT_EQ(html.find("<M1>"), std::string::npos);
    EXPECT_EQ(html.find("<note>"), std::string::npos);
    EXPECT_EQ(html.find("<msg>"), std::string::npos);
    EXPECT_EQ(html.find("<lib>"), std::string::npos);
    EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
    // Self-contained: no remote resources.
    EXPECT_EQ(html.find("http://"), std::string::npos);
    EXPECT_EQ(html.find("https://"), std::string::npos);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  }
}

TEST(HtmlPages, IndexHasOneRowPerUseCaseAndTheTotals) {
  UseCasePage a = hostile_page();
  UseCasePage b = hostile_page();
  b.name = "second";
  b.page = "second.html";
  b.golden = dvp::golden::CaseStatus::kPass;
  ReportTotals totals;
  totals.stages = {{"simulate", 1.25}, {"encode", 2.5}};
  totals.jobs = 2;
  totals.wall_s = 3.0;
  const std::string html = index_html({a, b}, totals);
  const std::string body =
      html.substr(html.find("<tbody>"), html.find("</tbody>") - html.find("<tbody>"));
  std::size_t rows = 0;
  for (std::size_t p = body.find("<tr>"); p != std::string::npos; p = body.find("<tr>", p + 1))
    ++rows;
  EXPECT_EQ(rows, 2u);
  EXPECT_NE(html.find("href=\"second.html\""), std::string::npos);
  EXPECT_NE(html.find("FAIL"), std::string::npos);
  EXPECT_NE(html.find(">pass<"), std::string::npos);
  EXPECT_NE(html.find("<td>simulate</td><td class=\"num\">1.25</td>"), std::string::npos);
  EXPECT_NE(html.find("wall time (2 jobs)"), std::string::npos);
  EXPECT_LT(html.find("<!-- timing:begin -->"), html.find("<!-- timing:end -->"));
}

TEST(HtmlPages, UseCasePageHasVideoStripPlotsAndGoldenTriplet) {
  UseCasePage u = hostile_page();
  u.video_webm = "t/video.webm";
  u.duration_s = 4.0;
  const std::string html = use_case_html(u);
  // No step data (no scrubber to drive it): the browser's own controls.
  EXPECT_NE(html.find("<video id=\"video\" class=\"scrub\" controls"), std::string::npos);
  EXPECT_NE(html.find("<source src=\"t/video.mp4\" type=\"video/mp4\">"), std::string::npos);
  EXPECT_NE(html.find("<source src=\"t/video.webm\" type=\"video/webm\">"), std::string::npos);
  EXPECT_NE(html.find("data-duration=\"4.000\""), std::string::npos);
  EXPECT_NE(html.find("src=\"t/key-00000.png\""), std::string::npos);
  EXPECT_NE(html.find("src=\"t/plot-speed.svg\""), std::string::npos);
  // A failing golden frame shows baseline, actual and diff in that order.
  const auto b = html.find("src=\"t/b.png\"");
  const auto a = html.find("src=\"t/a.png\"");
  const auto d = html.find("src=\"t/d.png\"");
  ASSERT_NE(b, std::string::npos);
  EXPECT_LT(b, a);
  EXPECT_LT(a, d);
  // A passing frame shows no images.
  u.golden_frames[0].pass = true;
  EXPECT_EQ(use_case_html(u).find("t/b.png"), std::string::npos);
}

// Every table a reader compares rows of sorts and filters; the script that does it
// ends the page, after every table.
TEST(HtmlPages, TablesAreSortableAndThePageEndsWithTheirScript) {
  const UseCasePage u = hostile_page();
  const std::string index = index_html({u}, ReportTotals{});
  EXPECT_NE(index.find("<table id=\"use-cases\" class=\"sortable\">"), std::string::npos);
  const std::string page = use_case_html(u);
  EXPECT_NE(page.find("<table id=\"mevs\" class=\"sortable\">"), std::string::npos);
  for (const std::string& html : {index, page}) {
    const auto script = html.find("table.sortable");
    ASSERT_NE(script, std::string::npos);
    EXPECT_GT(script, html.rfind("</table>"));
    EXPECT_EQ(html.substr(html.size() - 16), "</body>\n</html>\n");
  }
}

// A plot with a known data window gets a cursor for the scrubbed step, placed in percent
// of its picture; without the scrubber there is nothing for it to follow.
TEST(HtmlPages, PlotsCarryTheirDataWindowForTheStepCursor) {
  UseCasePage u = hostile_page();
  u.step_data = "{\"dt\":0.04,\"ids\":[],\"mev\":[],\"steps\":[]}";
  PlotWindow w;
  w.image_width_px = 500;
  w.image_height_px = 200;
  w.left_px = 50;
  w.top_px = 20;
  w.width_px = 400;
  w.height_px = 150;
  w.x0 = 0.0;
  w.x1 = 8.0;
  u.plots[0].window = w;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  u.plots[0].values = {{"<M1>", {14.25, nan, 1.0 / 3}}};
  const std::string html = use_case_html(u);
  // The values under the pointer: JSON in an attribute, escaped.
  EXPECT_NE(html.find("<figure class=\"plot\" data-x0=\"0\" data-x1=\"8\" data-left=\"10.0000\" "
                      "data-width=\"80.0000\" data-values=\"[[&quot;&lt;M1&gt;&quot;,[14.25,null,"
                      "0.3333]]]\">"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<div class=\"cursor\" style=\"top:10.0000%;height:75.0000%\">"),
            std::string::npos);
  u.step_data.clear();
  EXPECT_EQ(use_case_html(u).find("class=\"cursor\""), std::string::npos);
}

// A golden frame that failed: baseline | actual | diff in one row, and the actual over
// the baseline with a swipe / onion-skin slider.
TEST(HtmlPages, FailedGoldenFramesHaveASwipeAndOnionSkinComparison) {
  UseCasePage u = hostile_page();
  const std::string html = use_case_html(u);
  const auto compare = html.find("<div class=\"compare\">");
  ASSERT_NE(compare, std::string::npos);
  EXPECT_NE(html.find("<option value=\"onion\">onion skin</option>", compare), std::string::npos);
  EXPECT_NE(html.find("<img src=\"t/b.png\" alt=\"baseline\"><img class=\"over\" src=\"t/a.png\"",
                      compare),
            std::string::npos);
  EXPECT_NE(html.find("div.compare"), std::string::npos);  // its script
  u.golden_frames[0].pass = true;
  EXPECT_EQ(use_case_html(u).find("<div class=\"compare\">"), std::string::npos);
}

// The acceptance criteria: a count in the outcome table, then one row each with the
// status `dvp check` prints (an open criterion failing as expected reads "open").
TEST(HtmlPages, UseCasePageListsTheAcceptanceCriteriaWithPassOrFail) {
  UseCasePage u = hostile_page();
  EXPECT_EQ(use_case_html(u).find("id=\"criteria\""), std::string::npos);  // none declared
  u.criteria.push_back({"step 0: <M1> planned |dy| <= 0.3", 0.01, true, "", "<p>II.A</p>", ""});
  u.criteria.push_back({"step 9: M2 lane = 1", 0.0, false, "<never>", "", ""});
  u.criteria.push_back({"end: M1 speed >= 10", 8.0, false, "", "", "<known>"});
  const std::string html = use_case_html(u);
  EXPECT_NE(html.find("<a href=\"#criteria\">1 of 3 pass</a>"), std::string::npos);
  const auto table = html.find("<table id=\"criteria\" class=\"sortable\">");
  ASSERT_NE(table, std::string::npos);
  EXPECT_LT(html.find("<span class=\"pass\">pass</span></td><td>step 0: &lt;M1&gt;", table),
            html.find("<span class=\"fail\">FAIL</span></td><td>step 9", table));
  EXPECT_NE(html.find("<span class=\"none\">open</span></td><td>end: M1", table),
            std::string::npos);
  EXPECT_NE(html.find("known deviation: &lt;known&gt;", table), std::string::npos);
  EXPECT_NE(html.find("&lt;never&gt;", table), std::string::npos);
  EXPECT_NE(html.find("&lt;p&gt;II.A&lt;/p&gt;", table), std::string::npos);
}

// A sweep's pages: a run and its twin in another variant differ in title and say which
// variant and overrides they show; the back link names the sweep it leads to.
TEST(HtmlPages, SweepRunPageNamesItsVariantAndLeadsBackToTheSweep) {
  UseCasePage u = hostile_page();
  u.name = "gen_5_00001";
  u.title = "generated";
  u.step_data = "[]";
  EXPECT_NE(use_case_html(u).find("&larr; all use-cases</a>"), std::string::npos);
  UseCasePage twin = u;
  u.variant = "paper";
  twin.variant = "noncoop: mevs.cooperative=false";
  twin.back_label = "the sweep";
  const std::string a = use_case_html(u), b = use_case_html(twin);
  EXPECT_NE(a.find("<title>gen_5_00001 \u2014 paper \u2014 dvpsim report</title>"),
            std::string::npos)
      << a;
  EXPECT_NE(b.find("<p class=\"variant\">variant noncoop: mevs.cooperative=false</p>"),
            std::string::npos);
  EXPECT_NE(b.find("&larr; the sweep</a>"), std::string::npos);
  // No non-cooperative twin on the page: the step table is the run's own state.
  EXPECT_EQ(b.find("DVP run's state"), std::string::npos);
  EXPECT_NE(b.find("At the step: the run's vehicles"), std::string::npos);
}
