#include "dvp/reports/commonroad_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dvp/base/error.hpp"
#include "dvp/base/html_escape.hpp"

namespace dvp::reports {
namespace {

// xs:decimal has no exponent: fixed notation, to the micrometre (or microradian).
std::string decimal(double v) {
  std::string s = fmt::format("{:.6f}", v);
  if (s == "-0.000000") s = "0.000000";
  return s;
}

std::string point(double x, double y) {
  return fmt::format("<point><x>{}</x><y>{}</y></point>", decimal(x), decimal(y));
}

std::string exact(const char* name, const std::string& value) {
  return fmt::format("<{0}><exact>{1}</exact></{0}>", name, value);
}

// A state's elements, as CommonRoad's state and initialState types take them.
std::string state(const record::VehicleState& s, int step) {
  return fmt::format("<position>{}</position>{}{}{}{}{}", point(s.x, s.y),
                     exact("orientation", decimal(s.heading)), exact("time", std::to_string(step)),
                     exact("velocity", decimal(s.speed)), exact("acceleration", decimal(s.accel)),
                     exact("yawRate", decimal(s.yaw_rate)));
}

}  // namespace

std::string commonroad_xml(const record::RunRecord& run, const std::string& date) {
  const auto& sc = run.scenario;
  if (run.steps.size() < 2)
    throw InputError(sc.name, "a run of a single step has no trajectory to export");
  double x_min = 1e300, x_max = -1e300;
  for (const auto& st : run.steps) {
    for (const auto& v : st.vehicles)
      x_min = std::min(x_min, v.state.x), x_max = std::max(x_max, v.state.x);
  }
  x_min -= 20.0, x_max += 20.0;
  std::string t = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  t += fmt::format(
      "<commonRoad commonRoadVersion=\"2020a\" benchmarkID=\"{}\" date=\"{}\" author=\"dvpsim\" "
      "affiliation=\"dvpsim\" source=\"dvpsim run of scenario {}\" timeStepSize=\"{}\">\n",
      html_escape(sc.name), html_escape(date), html_escape(sc.name), fmt::format("{}", sc.dt_s));
  // CommonRoad's values for an unknown place.
  t += "  "
       "<location><geoNameId>-999</geoNameId><gpsLatitude>999</gpsLatitude><gpsLongitude>999</"
       "gpsLongitude>"
       "</location>\n";
  t += fmt::format("  <scenarioTags><simulated/>{}</scenarioTags>\n",
                   sc.road.lanes > 1 ? "<multi_lane/><parallel_lanes/>" : "<single_lane/>");
  const double w = sc.road.lane_width_m;
  for (int k = 0; k < sc.road.lanes; ++k) {
    t +=
        fmt::format("  <lanelet id=\"{}\"><leftBound>{}{}</leftBound><rightBound>{}{}</rightBound>",
                    k + 1, point(x_min, (k + 1) * w), point(x_max, (k + 1) * w),
                    point(x_min, k * w), point(x_max, k * w));
    if (k + 1 < sc.road.lanes)
      t += fmt::format("<adjacentLeft ref=\"{}\" drivingDir=\"same\"/>", k + 2);
    if (k > 0) t += fmt::format("<adjacentRight ref=\"{}\" drivingDir=\"same\"/>", k);
    t += "<laneletType>highway</laneletType></lanelet>\n";
  }
  for (std::size_t i = 0; i < sc.vehicles.size(); ++i) {
    const auto& spec = sc.vehicles[i].spec;
    t += fmt::format(
        "  <dynamicObstacle "
        "id=\"{}\"><type>car</type><shape><rectangle><length>{}</length><width>{}</width>"
        "</rectangle></shape><initialState>{}</initialState><trajectory>",
        100 + i, decimal(spec.length_m), decimal(spec.width_m),
        state(run.steps[0].vehicles[i].state, 0));
    for (std::size_t k = 1; k < run.steps.size(); ++k)
      t += fmt::format("<state>{}</state>",
                       state(run.steps[k].vehicles[i].state, static_cast<int>(k)));
    t += "</trajectory></dynamicObstacle>\n";
  }
  std::size_t ego = 0;
  for (std::size_t i = 0; i < sc.vehicles.size(); ++i) {
    if (sc.vehicles[i].spec.kind == record::VehicleKind::kMev) {
      ego = i;
      break;
    }
  }
  const auto& s = run.steps[0].vehicles[ego].state;
  t += fmt::format(
      "  <planningProblem id=\"{}\"><initialState><position>{}</position>{}{}{}{}{}</initialState>"
      "<goalState><time><intervalStart>0</intervalStart><intervalEnd>{}</intervalEnd></time></"
      "goalState>"
      "</planningProblem>\n",
      100 + sc.vehicles.size(), point(s.x, s.y), exact("velocity", decimal(s.speed)),
      exact("orientation", decimal(s.heading)), exact("yawRate", decimal(s.yaw_rate)),
      exact("slipAngle", "0"), exact("time", "0"), run.steps.size() - 1);
  return t + "</commonRoad>\n";
}

}  // namespace dvp::reports
