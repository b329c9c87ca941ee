// CommonRoad XML (2018b and 2020a) read with pugixml into commonroad_model.hpp's values.
// Only what the importer uses is read; everything is checked here, so the geometry code
// sees finite numbers and consistent references only. pugixml never loads external
// entities or a DTD, so a hostile file can cost memory (bounded by the input size limit)
// but reads nothing else.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <pugixml.hpp>
#include <set>
#include <system_error>

#include "commonroad_model.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/record/limits.hpp"

namespace dvp::record::commonroad {
namespace {

// Far above any public scenario (US-101 files have about 30 lanelets of 60 points and
// 60 obstacles): bounds what a hostile file can make the importer hold.
constexpr std::size_t kMaxElements = 100000;

class Reader {
 public:
  Reader(const std::string& where, double time_step_s) : where_(where), time_step_s_(time_step_s) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_, what); }

  double number(const pugi::xml_node& n, const std::string& what) const {
    return number(n.child_value(), what);
  }
  double number(std::string_view t, const std::string& what) const {
    while (!t.empty() && std::strchr(" \t\r\n", t.front())) t.remove_prefix(1);
    while (!t.empty() && std::strchr(" \t\r\n", t.back())) t.remove_suffix(1);
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    double v = 0.0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
      fail(fmt::format("{}: '{}' is not a finite number", what,
                       escape_control(std::string(t.substr(0, 40)))));
    return v;
  }
  double child_number(const pugi::xml_node& parent, const char* name,
                      const std::string& what) const {
    const auto c = parent.child(name);
    if (!c) fail(fmt::format("{} has no <{}>", what, name));
    return number(c, fmt::format("{} <{}>", what, name));
  }
  // <exact>, or the middle of <intervalStart> .. <intervalEnd>.
  double value(const pugi::xml_node& n, const std::string& what) const {
    if (const auto e = n.child("exact")) return number(e, what);
    if (n.child("intervalStart") && n.child("intervalEnd")) {
      const double a = child_number(n, "intervalStart", what),
                   b = child_number(n, "intervalEnd", what);
      if (b < a) fail(fmt::format("{}: interval end {} before its start {}", what, b, a));
      return a + (b - a) / 2;
    }
    fail(fmt::format("{} has neither <exact> nor <intervalStart> and <intervalEnd>", what));
  }
  std::string id(const pugi::xml_node& n, const char* kind) const {
    const std::string s = n.attribute("id").as_string();
    if (s.empty()) fail(fmt::format("a <{}> has no id", kind));
    if (s.size() > 64 || has_control_character(s) ||
        s.find_first_of("\"\\,= ") != std::string::npos)
      fail(fmt::format("<{}> id '{}' is not a plain id", kind, escape_control(s.substr(0, 64))));
    return s;
  }
  std::vector<Vec2> bound(const pugi::xml_node& lanelet, const char* name,
                          const std::string& what) const {
    const auto b = lanelet.child(name);
    if (!b) fail(fmt::format("{} has no <{}>", what, name));
    std::vector<Vec2> out;
    for (const auto p : b.children("point")) {
      if (out.size() == kMaxElements)
        fail(fmt::format("{} <{}> has more than {} points", what, name, kMaxElements));
      out.push_back({child_number(p, "x", what + " point"), child_number(p, "y", what + " point")});
    }
    if (out.size() < 2)
      fail(fmt::format("{} <{}> needs at least 2 points, has {}", what, name, out.size()));
    return out;
  }
  std::optional<Neighbour> neighbour(const pugi::xml_node& lanelet, const char* name,
                                     const std::string& what) const {
    const auto n = lanelet.child(name);
    if (!n) return std::nullopt;
    const std::string ref = n.attribute("ref").as_string();
    const std::string dir = n.attribute("drivingDir").as_string();
    if (ref.empty()) fail(fmt::format("{} <{}> has no ref", what, name));
    if (dir != "same" && dir != "opposite")
      fail(fmt::format("{} <{}> drivingDir must be same or opposite, got '{}'", what, name,
                       escape_control(dir)));
    return Neighbour{ref, dir == "same"};
  }
  Lanelet lanelet(const pugi::xml_node& n) const {
    Lanelet l;
    l.id = id(n, "lanelet");
    const std::string what = fmt::format("lanelet {}", l.id);
    l.left = bound(n, "leftBound", what);
    l.right = bound(n, "rightBound", what);
    for (const auto p : n.children("predecessor"))
      l.predecessors.emplace_back(p.attribute("ref").as_string());
    for (const auto s : n.children("successor"))
      l.successors.emplace_back(s.attribute("ref").as_string());
    l.left_of = neighbour(n, "adjacentLeft", what);
    l.right_of = neighbour(n, "adjacentRight", what);
    return l;
  }
  State state(const pugi::xml_node& n, const std::string& what) const {
    State s;
    const auto pos = n.child("position");
    if (!pos) fail(fmt::format("{} has no <position>", what));
    pugi::xml_node point = pos.child("point");
    if (!point) {
      for (const char* shape : {"rectangle", "circle"})
        if (const auto sh = pos.child(shape)) point = sh.child("center");
    }
    if (!point)
      fail(fmt::format("{}: only a point, rectangle or circle position can be imported", what));
    s.position = {child_number(point, "x", what + " position"),
                  child_number(point, "y", what + " position")};
    if (const auto o = n.child("orientation")) s.heading = value(o, what + " orientation");
    if (const auto v = n.child("velocity")) {
      s.speed = value(v, what + " velocity");
      s.has_speed = true;
    }
    const auto t = n.child("time");
    if (!t) fail(fmt::format("{} has no <time>", what));
    if (!t.child("exact")) fail(fmt::format("{}: a time interval cannot be replayed", what));
    const double step = number(t.child("exact"), what + " time");
    if (step != std::floor(step) || step < 0 || step > 1e7)
      fail(fmt::format("{}: time must be a time step (0, 1, 2, ...), got {}", what, step));
    s.step = static_cast<int>(step);
    return s;
  }
  // <rectangle> length and width, or a <circle>'s diameter both ways.
  void shape(const pugi::xml_node& n, Obstacle& o, const std::string& what) const {
    const auto sh = n.child("shape");
    if (!sh) fail(fmt::format("{} has no <shape>", what));
    if (const auto r = sh.child("rectangle")) {
      o.length_m = child_number(r, "length", what + " rectangle");
      o.width_m = child_number(r, "width", what + " rectangle");
    } else if (const auto c = sh.child("circle")) {
      o.length_m = o.width_m = 2 * child_number(c, "radius", what + " circle");
    } else {
      fail(fmt::format("{}: only rectangle and circle shapes can be imported", what));
    }
  }
  Obstacle obstacle(const pugi::xml_node& n, bool dynamic) const {
    Obstacle o;
    o.id = id(n, n.name());
    o.dynamic = dynamic;
    const std::string what = fmt::format("obstacle {}", o.id);
    o.type = n.child_value("type");
    if (o.type.size() > 64 || has_control_character(o.type))
      fail(fmt::format("{} has an unreadable <type>", what));
    shape(n, o, what);
    const auto init = n.child("initialState");
    if (!init) fail(fmt::format("{} has no <initialState>", what));
    o.states.push_back(state(init, what + " initial state"));
    if (dynamic) {
      for (const auto s : n.child("trajectory").children("state")) {
        if (static_cast<double>(o.states.size()) >= limits::kTrackSamples.max)
          fail(fmt::format("{}: more than the limit of {} trajectory states", what,
                           limits::kTrackSamples.max));
        o.states.push_back(state(s, fmt::format("{} trajectory state {}", what, o.states.size())));
        // Some files repeat the initial state as the trajectory's first.
        if (o.states.size() == 2 && o.states[1].step == o.states[0].step) {
          o.states.pop_back();
          continue;
        }
        if (o.states.back().step <= o.states[o.states.size() - 2].step)
          fail(fmt::format("{}: trajectory time steps must increase, got {} after {}", what,
                           o.states.back().step, o.states[o.states.size() - 2].step));
      }
      // A state without <velocity> (some state types give none): the speed its positions
      // imply, to the next state (the last: from the one before).
      for (std::size_t k = 0; k < o.states.size() && o.states.size() > 1; ++k) {
        if (o.states[k].has_speed) continue;
        const std::size_t a = k + 1 < o.states.size() ? k : k - 1, b = a + 1;
        const Vec2 pa = o.states[a].position, pb = o.states[b].position;
        o.states[k].speed = std::hypot(pb.x - pa.x, pb.y - pa.y) /
                            ((o.states[b].step - o.states[a].step) * time_step_s_);
      }
    }
    return o;
  }

 private:
  const std::string& where_;
  double time_step_s_;
};

}  // namespace

File parse_xml(const std::string& text, const std::string& where) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed =
      doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!parsed)
    throw InputError(where, fmt::format("not well-formed XML (byte {}): {}", parsed.offset,
                                        parsed.description()));
  const auto root = doc.child("commonRoad");
  if (!root) throw InputError(where, "not a CommonRoad scenario (no <commonRoad> element)");
  const std::string version = root.attribute("commonRoadVersion").as_string();
  if (version != "2018b" && version != "2020a")
    throw InputError(where,
                     fmt::format("commonRoadVersion '{}' cannot be imported (2018b and 2020a can)",
                                 escape_control(version.substr(0, 40))));
  const auto ts = root.attribute("timeStepSize");
  if (!ts) throw InputError(where, "<commonRoad> has no timeStepSize");
  const double time_step_s =
      Reader(where, 0.0).number(std::string_view(ts.value()), "timeStepSize");
  if (!(time_step_s >= limits::kStepS.min && time_step_s <= 10.0))
    throw InputError(where, fmt::format("timeStepSize must be in {}..10 s, got {}",
                                        limits::kStepS.min, time_step_s));
  const Reader rd(where, time_step_s);
  File f;
  f.version = version;
  f.benchmark_id = root.attribute("benchmarkID").as_string();
  f.time_step_s = time_step_s;
  std::size_t elements = 0;
  const auto count = [&] {
    if (++elements > kMaxElements)
      rd.fail(fmt::format("more than {} lanelets, obstacles and planning problems", kMaxElements));
  };
  std::set<std::string> ids;
  for (const auto n : root.children()) {
    const std::string_view name = n.name();
    if (name == "lanelet") {
      count();
      f.lanelets.push_back(rd.lanelet(n));
      if (!ids.insert(f.lanelets.back().id).second)
        rd.fail(fmt::format("id {} is used twice", f.lanelets.back().id));
    } else if (name == "obstacle" || name == "staticObstacle" || name == "dynamicObstacle") {
      count();
      bool dynamic = name == "dynamicObstacle";
      if (name == "obstacle") {
        const std::string role = n.child_value("role");
        if (role != "static" && role != "dynamic")
          rd.fail(
              fmt::format("obstacle {}: <role> must be static or dynamic", rd.id(n, "obstacle")));
        dynamic = role == "dynamic";
      }
      f.obstacles.push_back(rd.obstacle(n, dynamic));
      if (!ids.insert(f.obstacles.back().id).second)
        rd.fail(fmt::format("id {} is used twice", f.obstacles.back().id));
    } else if (name == "planningProblem") {
      count();
      PlanningProblem p;
      p.id = rd.id(n, "planningProblem");
      const auto init = n.child("initialState");
      if (!init) rd.fail(fmt::format("planning problem {} has no <initialState>", p.id));
      p.initial = rd.state(init, fmt::format("planning problem {} initial state", p.id));
      f.problems.push_back(p);
    }
  }
  return f;
}

}  // namespace dvp::record::commonroad
