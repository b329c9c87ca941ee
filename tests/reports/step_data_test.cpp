// The use-case page's step scrubber: the data embedded in the page (step_data.hpp) and
// the page around it (html.hpp): one data element, one script, both safe, and the
// side-by-side outcome table when a non-cooperative run is given.
#include "dvp/reports/step_data.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "dvp/reports/html.hpp"

namespace dvp::reports {
namespace {

record::VehicleRecord vehicle(const std::string& id, record::VehicleKind kind, double x) {
  record::VehicleRecord v;
  v.spec.id = id;
  v.spec.kind = kind;
  v.state.x = x;
  v.state.y = 1.25;
  v.state.speed = 8.0;
  v.state.accel = -0.5;
  return v;
}

record::RunRecord small_run() {
  record::RunRecord run;
  run.scenario.dt_s = 0.04;
  for (int k = 0; k < 3; ++k) {
    record::StepRecord s;
    s.step = k;
    s.t_s = 0.04 * k;
    auto m = vehicle("</script><script>alert(1)</script>", record::VehicleKind::kMev, 1.0 + k);
    m.planned = record::TrajectoryRecord{{{2.0 + k, 1.25}, {3.0 + k, 1.25}}, 12.5};
    m.desired = m.planned;
    if (k == 2) m.desired->points.back().y += 1.0;  // desire differs at the last step
    m.desired->cost = 3.25;
    m.importance = 0.75;
    s.vehicles = {m, vehicle("H1", record::VehicleKind::kHdv, 20.0)};
    s.vehicles.back().collided = k == 2;
    run.steps.push_back(s);
  }
  return run;
}

TEST(StepData, EveryStepAndVehicleWithCostsImportanceAndPlanEqualsDesire) {
  const std::string text = step_data_json(small_run());
  const auto j = nlohmann::json::parse(text);
  EXPECT_DOUBLE_EQ(j.at("dt").get<double>(), 0.04);
  ASSERT_EQ(j.at("ids").size(), 2u);
  EXPECT_EQ(j.at("ids")[0], "</script><script>alert(1)</script>");  // the JSON escapes decode back
  EXPECT_EQ(j.at("mev"), nlohmann::json::parse("[1,0]"));
  ASSERT_EQ(j.at("steps").size(), 3u);
  const auto& step1 = j.at("steps")[1];
  EXPECT_DOUBLE_EQ(step1[0].get<double>(), 0.04);
  const auto& m = step1[1][0];
  EXPECT_DOUBLE_EQ(m[0].get<double>(), 2.0);   // x
  EXPECT_DOUBLE_EQ(m[2].get<double>(), 8.0);   // speed
  EXPECT_DOUBLE_EQ(m[3].get<double>(), -0.5);  // accel
  EXPECT_DOUBLE_EQ(m[4].get<double>(), 12.5);  // planned cost
  EXPECT_DOUBLE_EQ(m[5].get<double>(), 3.25);  // desired cost
  EXPECT_DOUBLE_EQ(m[6].get<double>(), 0.75);  // K
  EXPECT_EQ(m[7], 1);                          // plan = desire
  EXPECT_EQ(j.at("steps")[2][1][0][7], 0);     // not at step 2
  const auto& h = step1[1][1];
  EXPECT_TRUE(h[4].is_null());  // HDVs have no costs or importance
  EXPECT_TRUE(h[6].is_null());
  EXPECT_EQ(j.at("steps")[2][1][1][8], 1);  // collided
  // Nothing in the text can end the <script> element it is embedded in.
  EXPECT_EQ(text.find('<'), std::string::npos);
  EXPECT_EQ(text, step_data_json(small_run()));  // same run, same bytes
}

TEST(StepData, UseCasePageEmbedsTheDataAndOneScriptAndShowsBothRuns) {
  UseCasePage u;
  u.name = "case";
  u.page = "case.html";
  u.video_mp4 = "case/video.mp4";
  u.metrics.steps = 3;
  u.metrics.collisions = 0;
  u.metrics.score = 1.5;
  u.step_data = step_data_json(small_run());
  u.fps = 25;
  RunMetrics nc;
  nc.collisions = 2;
  nc.score = 99.0;
  u.non_cooperative = Comparison{nc, "case/video-nc.mp4", 0.12, "case/run-nc.json"};
  u.moments.push_back({"closest approach", {2, 0.08, "case/key-00002.png"}});
  const std::string html = use_case_html(u);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto p = html.find(what); p != std::string::npos; p = html.find(what, p + 1)) ++n;
    return n;
  };
  // The data, the scrubber and every page's two (sortable tables, image comparison).
  EXPECT_EQ(count("<script"), 4u);
  EXPECT_EQ(count("<script>\n(function () {"), 3u);
  EXPECT_EQ(
      count("<script id=\"step-data\" type=\"application/json\">" + u.step_data + "</script>"), 1u);
  EXPECT_NE(html.find("id=\"scrub\" type=\"range\" min=\"0\" max=\"2\""), std::string::npos);
  EXPECT_NE(html.find("data-fps=\"25\""), std::string::npos);
  EXPECT_NE(html.find("id=\"step-table\""), std::string::npos);
  // The scrubber's script comes after the last video it drives.
  EXPECT_GT(html.find("<script>"), html.rfind("<video"));
  // Both runs: one outcome table with two columns, both videos.
  EXPECT_NE(html.find("<th>every MEV<br>non-cooperative</th>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"fail\">2</span>"), std::string::npos);
  EXPECT_NE(html.find("src=\"case/video-nc.mp4\""), std::string::npos);
  EXPECT_NE(html.find("href=\"case/run-nc.json\""), std::string::npos);
  EXPECT_EQ(count("<video"), 3u);
  // The slider drives every video: no native controls over their HUD rows.
  EXPECT_EQ(count("class=\"scrub\" controls"), 0u);
  // The video and its slider come before the outcome tables.
  EXPECT_LT(html.find("id=\"scrub\""), html.find("id=\"outcome\""));
  const std::string index = index_html({u}, {});
  EXPECT_NE(index.find("<th>non-cooperative</th>"), std::string::npos);
  EXPECT_NE(index.find("score 99.00"), std::string::npos);
  EXPECT_NE(index.find("<td class=\"num\" data-sort=\"2\">collisions"), std::string::npos);
  EXPECT_NE(index.find("src=\"case/key-00002.png\""), std::string::npos);
  EXPECT_NE(index.find("closest approach: step 2"), std::string::npos);
  // Without step data (no run behind the page): no scrubber, only every page's two.
  u.step_data.clear();
  const std::string bare = use_case_html(u);
  EXPECT_EQ(bare.find("step-data"), std::string::npos);
  EXPECT_EQ(bare.find("getElementById('scrub')"), std::string::npos);
  std::size_t scripts = 0;
  for (auto p = bare.find("<script"); p != std::string::npos; p = bare.find("<script", p + 1))
    ++scripts;
  EXPECT_EQ(scripts, 2u);
}

}  // namespace
}  // namespace dvp::reports
