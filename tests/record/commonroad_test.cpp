// `dvp import commonroad` on small hand-made CommonRoad files: a straight road turned to
// any angle, and the geometry and XML it must refuse.
#include "dvp/record/commonroad.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "dvp/base/error.hpp"

namespace dvp::record {
namespace {

// A road of `lanes` lanes `width` m wide along `theta`, in two slices of 60 m (lanelets
// 1.. and 11..), lane 0 the rightmost; `bend` moves the far end of every boundary
// sideways (a curve). An obstacle replays a lane change; the planning problem starts in
// lane 0 at the origin.
struct Road {
  int lanes = 3;
  double width = 3.5;
  double theta = 0.6;
  double bend = 0.0;
  double spacing = 10.0;  // between boundary points, 6 to a slice
  std::string version = "2020a";
  std::string extra_lanelet_xml;  // inside the first slice's lane 0
  std::string obstacles;          // replaces the default obstacle
};

std::string point(const Road& r, double s, double d) {
  // s along the road, d to its left of the right edge of lane 0 (lane 0's centre at the origin).
  const double dd = d - r.width / 2 + r.bend * (s / 120) * (s / 120);
  const double x = s * std::cos(r.theta) - dd * std::sin(r.theta),
               y = s * std::sin(r.theta) + dd * std::cos(r.theta);
  return fmt::format("<point><x>{}</x><y>{}</y></point>", x, y);
}

std::string bound(const Road& r, double s0, double d) {
  std::string b;
  for (int i = 0; i <= 6; ++i) b += point(r, s0 + i * r.spacing, d);
  return b;
}

std::string state(const Road& r, int step, double s, double d, double speed,
                  double heading_off = 0.0) {
  const double dd = d - r.width / 2;
  const double x = s * std::cos(r.theta) - dd * std::sin(r.theta),
               y = s * std::sin(r.theta) + dd * std::cos(r.theta);
  return fmt::format(
      "<position><point><x>{}</x><y>{}</y></point></position><orientation><exact>{}</exact></"
      "orientation>"
      "<time><exact>{}</exact></time><velocity><exact>{}</exact></velocity>",
      x, y, r.theta + heading_off, step, speed);
}

std::string xml(const Road& r) {
  std::string t = fmt::format(
      "<?xml version=\"1.0\"?>\n<commonRoad commonRoadVersion=\"{}\" timeStepSize=\"0.1\" "
      "benchmarkID=\"ZAM_Test-1_1_T-1\">\n",
      r.version);
  for (int slice = 0; slice < 2; ++slice) {
    for (int k = 0; k < r.lanes; ++k) {
      const int id = 1 + 10 * slice + k;
      t += fmt::format("<lanelet id=\"{}\"><leftBound>{}</leftBound><rightBound>{}</rightBound>",
                       id, bound(r, r.spacing * (6 * slice - 3), (k + 1) * r.width),
                       bound(r, r.spacing * (6 * slice - 3), k * r.width));
      if (slice == 1) t += fmt::format("<predecessor ref=\"{}\"/>", id - 10);
      if (slice == 0) t += fmt::format("<successor ref=\"{}\"/>", id + 10);
      if (k > 0) t += fmt::format("<adjacentRight ref=\"{}\" drivingDir=\"same\"/>", id - 1);
      if (k + 1 < r.lanes)
        t += fmt::format("<adjacentLeft ref=\"{}\" drivingDir=\"same\"/>", id + 1);
      if (slice == 0 && k == 0) t += r.extra_lanelet_xml;
      t += "</lanelet>\n";
    }
  }
  const bool v2018 = r.version == "2018b";
  const std::string open = v2018 ? "obstacle" : "dynamicObstacle";
  const std::string role = v2018 ? "<role>dynamic</role>" : "";
  if (r.obstacles.empty()) {
    t += fmt::format(
        "<{} id=\"100\">{}<type>car</type><shape><rectangle><length>4.5</length><width>1.8</width>"
        "</rectangle></shape><initialState>{}</initialState><trajectory>",
        open, role, state(r, 0, 20, 1.75, 10));
    for (int k = 1; k <= 20; ++k)
      t += fmt::format("<state>{}</state>", state(r, k, 20 + k * 1.0, 1.75 + 3.5 * k / 20.0, 10));
    t += fmt::format("</trajectory></{}>\n", open);
    t += fmt::format(
        "<{} id=\"101\">{}<type>parkedVehicle</type><shape><rectangle><length>4</length>"
        "<width>2</width></rectangle></shape><initialState>{}</initialState></{}>\n",
        v2018 ? "obstacle" : "staticObstacle", v2018 ? "<role>static</role>" : "",
        state(r, 0, 60, 2 * r.width + 1.75, 0), v2018 ? "obstacle" : "staticObstacle");
  } else {
    t += r.obstacles;
  }
  t +=
      fmt::format("<planningProblem id=\"200\"><initialState>{}</initialState></planningProblem>\n",
                  state(r, 0, 0, 1.75, 12));
  return t + "</commonRoad>\n";
}

std::string refusal(const std::string& text, const CommonRoadOptions& o = {}) {
  try {
    import_commonroad(text, "test.xml", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CommonRoadImport, StraightRoadTurnedOntoX) {
  for (const std::string version : {"2018b", "2020a"}) {
    SCOPED_TRACE(version);
    Road r;
    r.version = version;
    const auto im = import_commonroad(xml(r), "test.xml", {});
    const Scenario& sc = im.scenario;
    EXPECT_EQ(sc.name, "ZAM_Test-1_1_T-1");
    EXPECT_EQ(sc.road.lanes, 3);
    EXPECT_NEAR(sc.road.lane_width_m, 3.5, 1e-6);
    EXPECT_NEAR(im.summary.section_length_m, 120.0, 1e-6);
    EXPECT_LT(im.summary.boundary_offset_m, 1e-6);
    ASSERT_EQ(sc.vehicles.size(), 3u);
    const auto& ego = sc.vehicles[0];
    EXPECT_EQ(ego.spec.id, "ego");
    EXPECT_EQ(ego.spec.kind, VehicleKind::kMev);
    EXPECT_NEAR(ego.initial.x, 0.0, 1e-6);
    EXPECT_NEAR(ego.initial.y, 1.75, 1e-6);
    EXPECT_NEAR(ego.initial.heading, 0.0, 1e-6);
    EXPECT_EQ(ego.initial.speed, 12.0);
    const auto& car = sc.vehicles[1];
    EXPECT_EQ(car.spec.id, "100");
    EXPECT_TRUE(car.follows_track());
    ASSERT_EQ(car.track->samples.size(), 21u);
    EXPECT_NEAR(car.track->samples[20].t_s, 2.0, 1e-12);  // timeStepSize 0.1
    EXPECT_NEAR(car.track->samples[20].x, 40.0, 1e-6);
    EXPECT_NEAR(car.track->samples[20].y, 5.25, 1e-6);
    const auto& parked = sc.vehicles[2];
    EXPECT_EQ(parked.spec.kind, VehicleKind::kHdv);
    EXPECT_EQ(parked.initial.speed, 0.0);
    EXPECT_NEAR(parked.initial.y, 8.75, 1e-6);
    EXPECT_NEAR(sc.duration_s, 2.0, 1e-12);
    // Steps meet every sample: 0.1 s in three.
    EXPECT_NEAR(sc.dt_s * 3, 0.1, 1e-15);
  }
}

TEST(CommonRoadImport, MevChoice) {
  const std::string text = xml(Road{});
  const auto all = import_commonroad(text, "test.xml", {"", "all", std::nullopt}).scenario;
  EXPECT_EQ(all.vehicles[1].spec.kind, VehicleKind::kMev);
  EXPECT_EQ(all.vehicles[2].spec.kind, VehicleKind::kHdv);  // static obstacles stay obstacles
  const auto listed = import_commonroad(text, "test.xml", {"", "ego,100", std::nullopt}).scenario;
  EXPECT_EQ(listed.vehicles[1].spec.kind, VehicleKind::kMev);
  const auto none = import_commonroad(text, "test.xml", {"", "none", std::nullopt}).scenario;
  ASSERT_EQ(none.vehicles.size(), 2u);
  EXPECT_EQ(none.vehicles[0].spec.id, "100");
  EXPECT_NE(refusal(text, {"", "ego,999", std::nullopt})
                .find("--mev: test.xml has no dynamic obstacle '999'"),
            std::string::npos);
}

TEST(CommonRoadImport, TrajectoriesAsSomeFilesWriteThem) {
  // The initial state repeated as the trajectory's first, and states without <velocity>:
  // their speed is the one their positions imply.
  Road r;
  std::string text = xml(r);
  text.replace(text.find("<trajectory>"), 12,
               "<trajectory><state>" + state(r, 0, 20, 1.75, 10) + "</state>");
  for (auto at = text.find("<velocity><exact>10</exact></velocity>"); at != std::string::npos;
       at = text.find("<velocity><exact>10</exact></velocity>"))
    text.erase(at, 38);
  const auto sc = import_commonroad(text, "test.xml", {}).scenario;
  const auto& track = sc.vehicles[1].track->samples;
  ASSERT_EQ(track.size(), 21u);
  EXPECT_NEAR(track[0].speed, std::hypot(1.0, 0.175) / 0.1, 1e-6);
  EXPECT_NEAR(track[20].speed, std::hypot(1.0, 0.175) / 0.1, 1e-6);
}

TEST(CommonRoadImport, RefusesWhatTheRoadCannotHold) {
  Road short_road;
  short_road.spacing = 3.0;
  EXPECT_NE(refusal(xml(short_road)).find("is 36 m long, shorter than the 50 m a road needs"),
            std::string::npos)
      << refusal(xml(short_road));
  Road curved;
  curved.bend = 8.0;
  EXPECT_NE(refusal(xml(curved)).find("not a straight road of even lanes"), std::string::npos)
      << refusal(xml(curved));
  Road oncoming;
  oncoming.lanes = 1;
  oncoming.extra_lanelet_xml = "<adjacentLeft ref=\"50\" drivingDir=\"opposite\"/>";
  EXPECT_NE(refusal(xml(oncoming)).find("oncoming traffic"), std::string::npos)
      << refusal(xml(oncoming));
  Road merging;
  merging.extra_lanelet_xml = "";
  std::string m = xml(merging);
  m.replace(m.find("<predecessor ref=\"1\"/>"), 22,
            "<predecessor ref=\"1\"/><predecessor ref=\"77\"/>");
  EXPECT_NE(refusal(m).find("merging lanes"), std::string::npos) << refusal(m);
  Road against;
  against.obstacles = fmt::format(
      "<dynamicObstacle "
      "id=\"9\"><type>car</type><shape><rectangle><length>4</length><width>2</width></rectangle>"
      "</shape><initialState>{}</initialState></dynamicObstacle>",
      state(against, 0, 30, 5.25, 10, std::numbers::pi));
  EXPECT_NE(refusal(xml(against)).find("obstacle 9 drives against the lanes"), std::string::npos);
}

std::string without_planning_problem(std::string text) {
  for (auto at = text.find("planningProblem"); at != std::string::npos;
       at = text.find("planningProblem"))
    text.replace(at, 15, "someProblem");
  return text;
}

TEST(CommonRoadImport, BadXmlIsOneLineNamingTheFile) {
  const std::string good = xml(Road{});
  for (const auto& [text, problem] : std::vector<std::pair<std::string, std::string>>{
           {"<commonRoad", "not well-formed XML"},
           {"<root/>", "not a CommonRoad scenario"},
           {std::string(good).replace(good.find("2020a"), 5, "2017a"), "commonRoadVersion '2017a'"},
           {std::string(good).replace(good.find("timeStepSize=\"0.1\""), 18,
                                      "timeStepSize=\"nan\""),
            "timeStepSize"},
           {std::string(good).replace(good.find("<exact>12</exact>"), 17, "<exact>1e999</exact>"),
            "not a finite number"},
           {without_planning_problem(good), "no planning problem"},
           {std::string(good).replace(good.find("<time><exact>2</exact>"), 22,
                                      "<time><exact>1</exact>"),
            "time steps must increase"},
       }) {
    const std::string e = refusal(text);
    EXPECT_EQ(e.rfind("test.xml: ", 0), 0u) << e;
    EXPECT_NE(e.find(problem), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace dvp::record
