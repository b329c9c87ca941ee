// run.json (schema dvpsim.run/1, docs/run-record.md): nlohmann::ordered_json keeps the key
// order fixed and prints doubles as the shortest text that round-trips, so one record
// always gives the same bytes.
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <type_traits>
#include <variant>
#include <vector>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/record/limits.hpp"
#include "dvp/record/parameter_registry.hpp"
#include "dvp/record/record.hpp"
#include "step_text.hpp"

namespace dvp::record {
namespace {

using Json = nlohmann::ordered_json;

Json state_fields(Json j, const VehicleState& s) {
  j["x"] = s.x;
  j["y"] = s.y;
  j["heading"] = s.heading;
  j["speed"] = s.speed;
  j["accel"] = s.accel;
  j["yaw_rate"] = s.yaw_rate;
  return j;
}

Json spec_fields(const VehicleSpec& v) {
  Json j{
      {"id", v.id}, {"kind", to_string(v.kind)}, {"length_m", v.length_m}, {"width_m", v.width_m}};
  if (v.kind == VehicleKind::kMev) j["mode"] = to_string(v.mode);
  return j;
}

// Keys in the kind's field order, each as its type writes it (steps and lanes as integers).
Json to_json(const Criterion& c) {
  Json j{{"kind", c.kind}, {"paper", c.paper}};
  if (!c.open.empty()) j["open"] = c.open;
  const KindSpec* kind = criterion_kind(c.kind);
  for (const auto& f : kind ? kind->fields : std::vector<FieldSpec>{}) {
    const auto it = c.fields.find(f.key);
    if (it == c.fields.end()) continue;
    std::visit(
        [&](const auto& v) {
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>) {
            if (f.type == FieldType::kInteger)
              j[f.key] = static_cast<std::int64_t>(v);
            else
              j[f.key] = v;
          } else {
            j[f.key] = v;
          }
        },
        it->second);
  }
  return j;
}

// Columns, as a scenario file writes them.
Json to_json(const RecordedTrack& t) {
  Json cols{{"t_s", Json::array()},
            {"x", Json::array()},
            {"y", Json::array()},
            {"heading", Json::array()},
            {"speed", Json::array()}};
  for (const auto& p : t.samples) {
    cols["t_s"].push_back(p.t_s);
    cols["x"].push_back(p.x);
    cols["y"].push_back(p.y);
    cols["heading"].push_back(p.heading);
    cols["speed"].push_back(p.speed);
  }
  return cols;
}

Json to_json(const Scenario& sc) {
  Json weights = Json::object();
  for_each_weight(sc.weights, [&](std::string_view k, double v) {
    if (!find_parameter(k, false)->recorded_only_when_on || v != 0) weights[std::string(k)] = v;
  });
  Json planner = Json::object();
  for_each_planner_setting(sc.planner, [&](std::string_view k, auto v) {
    if (!find_parameter(k, true)->recorded_only_when_on || v != 0) planner[std::string(k)] = v;
  });
  Json vehicles = Json::array();
  for (const auto& v : sc.vehicles) {
    Json j = state_fields(spec_fields(v.spec), v.initial);
    // Only for a vehicle that has one, so records of scenarios without tracks keep their bytes.
    if (v.track) j["track"] = to_json(*v.track);
    vehicles.push_back(std::move(j));
  }
  Json j{{"name", sc.name},
         {"title", sc.title},
         {"figure", sc.figure},
         {"profile", std::string(to_string(sc.profile))},
         {"duration_s", sc.duration_s},
         {"dt_s", sc.dt_s},
         {"seed", sc.seed},
         {"road", {{"lanes", sc.road.lanes}, {"lane_width_m", sc.road.lane_width_m}}},
         {"prediction",
          {{"points", sc.prediction.points},
           {"dt_s", sc.prediction.dt_s},
           {"decimation", sc.prediction.decimation}}},
         {"weights", weights},
         {"planner", planner},
         {"v2v",
          {{"latency_steps", sc.v2v.latency_steps},
           {"loss", sc.v2v.loss},
           {"timeout_steps", sc.v2v.timeout_steps}}}};
  if (sc.view) {
    j["view"] = {{"x_min_m", sc.view->x_min_m},
                 {"x_max_m", sc.view->x_max_m},
                 {"y_min_m", sc.view->y_min_m},
                 {"y_max_m", sc.view->y_max_m}};
  }
  j["vehicles"] = vehicles;
  j["overrides"] = sc.overrides;
  // Only when there are some, so records of scenarios without criteria keep their bytes.
  if (!sc.expect.empty()) {
    Json expect = Json::array();
    for (const auto& c : sc.expect) expect.push_back(to_json(c));
    j["expect"] = expect;
  }
  return j;
}

// --- reading: every value is checked against limits.hpp, and every error names its
// JSON pointer (RFC 6901, "/steps/3/vehicles/0/x"), so a hand-edited or hostile record
// fails at load with one line, never later in the renderer.

namespace lim = limits;
// What a run can reach from plausible starts (limits.hpp): 600 s at 100 m/s is 6e4 m.
constexpr lim::Range kRecordPositionM = lim::kViewM;
constexpr lim::Range kRecordMagnitude{-1e6, 1e6};  // speeds, accelerations, headings, rates
constexpr lim::Range kAnyFinite{-1.7e308, 1.7e308};

// nlohmann's text without its "[json.exception.parse_error.101] " tag.
std::string library_message(const nlohmann::json::exception& e) {
  const std::string_view what = e.what();
  const auto tag_end = what.find("] ");
  return std::string(tag_end == std::string_view::npos ? what : what.substr(tag_end + 2));
}

struct Reader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
    throw InputError(file, fmt::format("{}: {}", pointer.empty() ? "/" : pointer, what));
  }
  static std::string at(const std::string& pointer, std::string_view key) {
    return fmt::format("{}/{}", pointer, key);
  }
  static std::string at(const std::string& pointer, std::size_t index) {
    return fmt::format("{}/{}", pointer, index);
  }

  const Json& field(const Json& j, const std::string& pointer, const char* key) const {
    if (!j.is_object()) fail(pointer, "expected an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(pointer, fmt::format("missing field '{}'", key));
    return *it;
  }
  double number(const Json& j, const std::string& pointer, const char* key,
                lim::Range range = kAnyFinite) const {
    const auto& v = field(j, pointer, key);
    if (!v.is_number()) fail(at(pointer, key), "expected a number");
    const double d = v.get<double>();
    if (!is_finite(d)) fail(at(pointer, key), "expected a finite number");
    if (!range.contains(d))
      fail(at(pointer, key), fmt::format("expected {}..{}, got {}", range.min, range.max, d));
    return d;
  }
  // Range-checked as a 64-bit value before narrowing, so 4294967299 lanes is never 3.
  int integer(const Json& j, const std::string& pointer, const char* key, lim::Range range) const {
    const auto& v = field(j, pointer, key);
    if (!v.is_number_integer()) fail(at(pointer, key), "expected an integer");
    // Compared as doubles only after the sign is known: every range bound is far below 2^53.
    const double d = v.is_number_unsigned() ? static_cast<double>(v.get<std::uint64_t>())
                                            : static_cast<double>(v.get<std::int64_t>());
    const bool in = range.contains(d);
    if (!in)
      fail(at(pointer, key),
           fmt::format("expected an integer in {}..{}, got {}", range.min, range.max, v.dump()));
    return static_cast<int>(v.get<std::int64_t>());
  }
  std::string string(const Json& j, const std::string& pointer, const char* key) const {
    const auto& v = field(j, pointer, key);
    if (!v.is_string()) fail(at(pointer, key), "expected a string");
    auto s = v.get<std::string>();
    if (has_control_character(s)) fail(at(pointer, key), "must not contain control characters");
    return s;
  }
  const Json& array(const Json& j, const std::string& pointer, const char* key) const {
    const auto& v = field(j, pointer, key);
    if (!v.is_array()) fail(at(pointer, key), "expected an array");
    return v;
  }

  VehicleSpec spec(const Json& j, const std::string& pointer) const {
    VehicleSpec v;
    v.id = string(j, pointer, "id");
    if (v.id.empty()) fail(at(pointer, "id"), "must not be empty");
    const auto kind = string(j, pointer, "kind");
    const auto k = kind_named(kind);
    if (!k) fail(at(pointer, "kind"), fmt::format("expected \"mev\" or \"hdv\", got \"{}\"", kind));
    v.kind = *k;
    v.length_m = number(j, pointer, "length_m", lim::kLengthM);
    v.width_m = number(j, pointer, "width_m", lim::kWidthM);
    if (v.kind == VehicleKind::kMev) {
      const auto mode = string(j, pointer, "mode");
      const auto m = mode_named(mode);
      if (!m)
        fail(at(pointer, "mode"),
             fmt::format("expected \"cooperative\" or \"non_cooperative\", got \"{}\"", mode));
      v.mode = *m;
    }
    return v;
  }
  VehicleState state(const Json& j, const std::string& pointer) const {
    return {number(j, pointer, "x", kRecordPositionM),
            number(j, pointer, "y", kRecordPositionM),
            number(j, pointer, "heading", kRecordMagnitude),
            number(j, pointer, "speed", kRecordMagnitude),
            number(j, pointer, "accel", kRecordMagnitude),
            number(j, pointer, "yaw_rate", kRecordMagnitude)};
  }
  // [[x, y], ...], at most the prediction's points.
  std::vector<Point> points(const Json& pts, const std::string& pointer, int max_points) const {
    if (!pts.is_array()) fail(pointer, "expected an array of [x, y]");
    if (pts.size() > static_cast<std::size_t>(max_points))
      fail(pointer,
           fmt::format("{} points, more than the prediction's {}", pts.size(), max_points));
    std::vector<Point> out;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto& p = pts[i];
      const auto pp = at(pointer, i);
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        fail(pp, "expected [x, y]");
      const Point q{p[0].get<double>(), p[1].get<double>()};
      if (!is_finite(q.x) || !is_finite(q.y) || !kRecordPositionM.contains(q.x) ||
          !kRecordPositionM.contains(q.y))
        fail(pp, fmt::format("expected finite numbers in {}..{}", kRecordPositionM.min,
                             kRecordPositionM.max));
      out.push_back(q);
    }
    return out;
  }
  TrajectoryRecord trajectory(const Json& j, const std::string& pointer, int max_points) const {
    TrajectoryRecord t;
    t.cost = number(j, pointer, "cost");
    t.points = points(field(j, pointer, "points"), at(pointer, "points"), max_points);
    return t;
  }
  // Columns of equal length, held to the rules a scenario file's track is.
  RecordedTrack track(const Json& j, const std::string& pointer) const {
    static constexpr const char* kColumns[] = {"t_s", "x", "y", "heading", "speed"};
    std::size_t n = 0;
    for (const char* c : kColumns) {
      const auto& col = array(j, pointer, c);
      if (static_cast<double>(col.size()) > lim::kTrackSamples.max)
        fail(at(pointer, c), fmt::format("{} samples, more than the limit of {}", col.size(),
                                         lim::kTrackSamples.max));
      if (c != kColumns[0] && col.size() != n)
        fail(at(pointer, c), fmt::format("expected {} samples, got {}", n, col.size()));
      n = col.size();
    }
    RecordedTrack t;
    t.samples.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      double* fields[] = {&t.samples[i].t_s, &t.samples[i].x, &t.samples[i].y,
                          &t.samples[i].heading, &t.samples[i].speed};
      for (std::size_t c = 0; c < 5; ++c) {
        const auto& v = j[kColumns[c]][i];
        if (!v.is_number()) fail(at(at(pointer, kColumns[c]), i), "expected a number");
        *fields[c] = v.get<double>();
      }
    }
    std::size_t sample = 0;
    if (auto problem = track_problem(t, sample); !problem.empty()) fail(pointer, problem);
    return t;
  }
  View view(const Json& v, const std::string& pointer) const {
    const View out{
        number(v, pointer, "x_min_m", lim::kViewM), number(v, pointer, "x_max_m", lim::kViewM),
        number(v, pointer, "y_min_m", lim::kViewM), number(v, pointer, "y_max_m", lim::kViewM)};
    if (!(out.x_max_m > out.x_min_m) || !(out.y_max_m > out.y_min_m))
      fail(pointer, "expected x_max_m > x_min_m and y_max_m > y_min_m");
    return out;
  }

  Scenario scenario(const Json& j) const {
    const std::string p = "/scenario";
    Scenario sc;
    sc.name = string(j, p, "name");
    sc.title = string(j, p, "title");
    sc.figure = string(j, p, "figure");
    // Records written before profiles existed hold the paper's planner (their weights and
    // planner blocks below say so in full).
    if (j.contains("profile")) {
      const std::string name = string(j, p, "profile");
      const auto profile = profile_named(name);
      if (!profile) fail(at(p, "profile"), "expected \"paper\" or \"safe\"");
      sc.profile = *profile;
    }
    sc.duration_s = number(j, p, "duration_s", lim::kDurationS);
    sc.dt_s = number(j, p, "dt_s", lim::kStepS);
    const auto& seed = field(j, p, "seed");
    if (!seed.is_number_unsigned()) fail(at(p, "seed"), "expected an unsigned integer");
    sc.seed = seed.get<std::uint64_t>();
    const auto& road = field(j, p, "road");
    sc.road.lanes = integer(road, at(p, "road"), "lanes", lim::kLanes);
    sc.road.lane_width_m = number(road, at(p, "road"), "lane_width_m", lim::kLaneWidthM);
    const auto& pred = field(j, p, "prediction");
    sc.prediction.points = integer(pred, at(p, "prediction"), "points", lim::kPredictionPoints);
    sc.prediction.dt_s = number(pred, at(p, "prediction"), "dt_s", lim::kStepS);
    sc.prediction.decimation = integer(pred, at(p, "prediction"), "decimation", lim::kDecimation);
    const auto& w = field(j, p, "weights");
    for_each_weight(sc.weights, [&](std::string_view k, double& v) {
      if (find_parameter(k, false)->recorded_only_when_on && !w.contains(std::string(k)))
        v = 0.0;
      else
        v = number(w, at(p, "weights"), std::string(k).c_str(), find_parameter(k, false)->range);
    });
    const auto& pl = field(j, p, "planner");
    for_each_planner_setting(sc.planner, [&](std::string_view k, auto& v) {
      const std::string key(k);
      const ParameterInfo& info = *find_parameter(k, true);
      if (info.recorded_only_when_on && !pl.contains(key)) {
        v = 0;
      } else if constexpr (std::is_same_v<std::remove_reference_t<decltype(v)>, int>) {
        v = integer(pl, at(p, "planner"), key.c_str(), info.range);
      } else {
        v = number(pl, at(p, "planner"), key.c_str(), info.range);
      }
    });
    // Records written before [v2v] existed have none: the paper's link.
    if (j.contains("v2v")) {
      const auto& v = j["v2v"];
      const auto vp = at(p, "v2v");
      sc.v2v = {integer(v, vp, "latency_steps", lim::kLatencySteps),
                number(v, vp, "loss", lim::kLoss),
                integer(v, vp, "timeout_steps", lim::kTimeoutSteps)};
    }
    if (j.contains("view")) sc.view = view(j["view"], at(p, "view"));
    const auto& vs = array(j, p, "vehicles");
    if (vs.empty() || static_cast<double>(vs.size()) > lim::kVehicles.max)
      fail(at(p, "vehicles"),
           fmt::format("expected 1..{} vehicles, got {}", lim::kVehicles.max, vs.size()));
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const auto vp = at(at(p, "vehicles"), i);
      VehicleSetup v{spec(vs[i], vp), state(vs[i], vp), std::nullopt};
      if (vs[i].contains("track")) v.track = track(vs[i]["track"], at(vp, "track"));
      sc.vehicles.push_back(std::move(v));
    }
    const auto& overrides = array(j, p, "overrides");
    for (std::size_t i = 0; i < overrides.size(); ++i) {
      if (!overrides[i].is_string()) fail(at(at(p, "overrides"), i), "expected a string");
      sc.overrides.push_back(overrides[i].get<std::string>());
      if (has_control_character(sc.overrides.back()))
        fail(at(at(p, "overrides"), i), "must not contain control characters");
    }
    // Records of scenarios without criteria have no "expect".
    if (j.contains("expect")) {
      const auto& expect = array(j, p, "expect");
      for (std::size_t i = 0; i < expect.size(); ++i)
        sc.expect.push_back(criterion(expect[i], at(at(p, "expect"), i), sc));
    }
    return sc;
  }

  // A criterion as to_json writes it, held to the rules the scenario loader applies.
  Criterion criterion(const Json& j, const std::string& pointer, const Scenario& sc) const {
    Criterion c;
    c.kind = string(j, pointer, "kind");
    c.paper = string(j, pointer, "paper");
    if (j.contains("open")) c.open = string(j, pointer, "open");
    for (const auto& [key, v] : j.items()) {
      if (key == "kind" || key == "paper" || key == "open") continue;
      const auto vp = at(pointer, key);
      if (v.is_boolean()) {
        c.fields[key] = v.get<bool>();
      } else if (v.is_number()) {
        c.fields[key] = v.get<double>();
      } else if (v.is_string()) {
        c.fields[key] = v.get<std::string>();
        if (has_control_character(v.get<std::string>()))
          fail(vp, "must not contain control characters");
      } else if (v.is_array() &&
                 std::all_of(v.begin(), v.end(), [](const Json& e) { return e.is_string(); })) {
        c.fields[key] = v.get<std::vector<std::string>>();
      } else {
        fail(vp, "expected a flag, a number, a string or a list of vehicle ids");
      }
    }
    if (auto problem = criterion_problem(c, sc); !problem.empty()) fail(pointer, problem);
    return c;
  }

  // Steps are 0, 1, 2, ... in order, each holding the scenario's vehicles in scenario
  // order: what the writer makes and what every reader downstream relies on.
  StepRecord step(const Json& j, std::size_t index, const Scenario& sc) const {
    const auto sp = at("/steps", index);
    StepRecord st;
    st.step = integer(j, sp, "step", {0, lim::kDurationS.max / lim::kStepS.min});
    if (static_cast<std::size_t>(st.step) != index)
      fail(at(sp, "step"), fmt::format("expected {}, got {}", index, st.step));
    st.t_s = number(j, sp, "t_s", {0.0, lim::kDurationS.max + lim::kStepS.max});
    const auto& vs = array(j, sp, "vehicles");
    if (vs.size() != sc.vehicles.size())
      fail(at(sp, "vehicles"), fmt::format("expected the scenario's {} vehicles, got {}",
                                           sc.vehicles.size(), vs.size()));
    for (std::size_t k = 0; k < vs.size(); ++k) {
      const auto vp = at(at(sp, "vehicles"), k);
      VehicleRecord v;
      v.spec = spec(vs[k], vp);
      if (v.spec.id != sc.vehicles[k].spec.id || v.spec.kind != sc.vehicles[k].spec.kind ||
          v.spec.mode != sc.vehicles[k].spec.mode)
        fail(at(vp, "id"), fmt::format("expected {} '{}' (scenario order), got {} '{}'",
                                       to_string(sc.vehicles[k].spec.kind), sc.vehicles[k].spec.id,
                                       to_string(v.spec.kind), v.spec.id));
      v.state = state(vs[k], vp);
      const auto& collided = field(vs[k], vp, "collided");
      if (!collided.is_boolean()) fail(at(vp, "collided"), "expected true or false");
      v.collided = collided.get<bool>();
      const int n = sc.prediction.points;
      if (vs[k].contains("planned")) v.planned = trajectory(vs[k]["planned"], at(vp, "planned"), n);
      if (vs[k].contains("desired")) v.desired = trajectory(vs[k]["desired"], at(vp, "desired"), n);
      if (v.spec.kind == VehicleKind::kMev) v.importance = number(vs[k], vp, "importance");
      if (vs[k].contains("forecast")) v.forecast = points(vs[k]["forecast"], at(vp, "forecast"), n);
      if (vs[k].contains("lost_by")) v.lost_by = receivers(vs[k]["lost_by"], at(vp, "lost_by"), sc);
      st.vehicles.push_back(std::move(v));
    }
    return st;
  }

  // lost_by: MEV ids of the scenario.
  std::vector<std::string> receivers(const Json& j, const std::string& p,
                                     const Scenario& sc) const {
    if (!j.is_array()) fail(p, "expected an array of vehicle ids");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_string()) fail(at(p, i), "expected a vehicle id");
      const auto id = j[i].get<std::string>();
      const bool mev =
          std::any_of(sc.vehicles.begin(), sc.vehicles.end(), [&](const VehicleSetup& v) {
            return v.spec.id == id && v.spec.kind == VehicleKind::kMev;
          });
      if (!mev) fail(at(p, i), fmt::format("no MEV '{}' in the scenario", id));
      out.push_back(id);
    }
    return out;
  }

  CollisionRecord collision(const Json& j, std::size_t index, const Scenario& sc,
                            std::size_t steps) const {
    const auto cp = at("/collisions", index);
    CollisionRecord c{integer(j, cp, "step", {0, static_cast<double>(steps)}), string(j, cp, "a"),
                      string(j, cp, "b"), number(j, cp, "cost")};
    for (const auto* id : {&c.a, &c.b}) {
      const bool known = std::any_of(sc.vehicles.begin(), sc.vehicles.end(),
                                     [&](const VehicleSetup& v) { return v.spec.id == *id; });
      if (!known)
        fail(at(cp, id == &c.a ? "a" : "b"), fmt::format("no vehicle '{}' in the scenario", *id));
    }
    return c;
  }
};

}  // namespace

// The same bytes as the whole document printed with indent 1: the document but its steps
// as a tree (the tree of a record is several times its text), the steps written as text
// straight away (step_text.hpp) and spliced in where an empty array stands in the rest
// of the document; that marker (a line of one space and "steps": []) is unique, since no
// string value holds a raw line feed.
void write_json(const RunRecord& r, std::ostream& out, int threads) {
  const auto& sc = r.scenario;
  Json collisions = Json::array();
  for (const auto& c : r.collisions)
    collisions.push_back(Json{{"step", c.step}, {"a", c.a}, {"b", c.b}, {"cost", c.cost}});
  const Json j{{"schema", kRunSchema},
               {"scenario", to_json(sc)},
               {"dt_s", sc.dt_s},
               {"prediction",
                {{"points", sc.prediction.points},
                 {"dt_s", sc.prediction.dt_s},
                 {"decimation", sc.prediction.decimation}}},
               {"road",
                {{"lanes", sc.road.lanes},
                 {"lane_width_m", sc.road.lane_width_m},
                 {"y_min_m", sc.road.y_min_m()},
                 {"y_max_m", sc.road.y_max_m()}}},
               {"steps", Json::array()},
               {"collisions", collisions},
               {"outcome",
                {{"collision_cost", r.outcome.collision_cost},
                 {"halting_cost", r.outcome.halting_cost},
                 {"score", r.outcome.score}}}};
  const std::string rest = j.dump(1);
  const std::string marker = "\n \"steps\": []";
  const std::size_t at = rest.find(marker);
  out.write(rest.data(), static_cast<std::streamsize>(at));
  out << "\n \"steps\": [";
  detail::write_steps(out, r.steps, threads);
  out << (r.steps.empty() ? "]" : "\n ]");
  const std::size_t after = at + marker.size();
  out.write(rest.data() + after, static_cast<std::streamsize>(rest.size() - after));
  out << "\n";
}

std::uint64_t record_bytes_bound(const Scenario& sc) {
  // Widths in write_json's layout (indent 1), numbers at their longest (24 characters,
  // "-1.2345678901234567e-308"), strings at twice their bytes (a quote or a backslash is
  // escaped): a vehicle's own fields at depth 5, a point of a trajectory at depth 7.
  constexpr std::uint64_t kStep = 96, kVehicle = 512, kTrajectory = 96, kPoint = 86, kList = 32,
                          kCollision = 96;
  const std::uint64_t points = static_cast<std::uint64_t>(sc.prediction.points);
  std::uint64_t mev_ids = 0, ids = 0;
  for (const auto& v : sc.vehicles) {
    ids += v.spec.id.size();
    if (v.spec.kind == VehicleKind::kMev) mev_ids += 10 + 2 * v.spec.id.size();
  }
  std::uint64_t step = kStep;
  for (const auto& v : sc.vehicles) {
    step += kVehicle + 2 * v.spec.id.size();
    if (v.spec.kind == VehicleKind::kMev) {
      step += 2 * (kTrajectory + points * kPoint);
      if (sc.v2v.loss > 0.0) step += kList + mev_ids;  // lost_by: the receivers
    } else {
      step += kList + points * kPoint;  // the forecast
    }
  }
  const std::uint64_t n = sc.vehicles.size();
  const std::uint64_t collisions = n * (n - 1) / 2 * kCollision + 2 * (n > 0 ? n - 1 : 0) * ids;
  RunRecord head;
  head.scenario = sc;
  const std::uint64_t rest = to_json_text(head).size();
  return rest + (static_cast<std::uint64_t>(sc.steps()) + 1) * step + collisions;
}

std::string to_json_text(const RunRecord& record) {
  std::ostringstream out;
  write_json(record, out);
  return std::move(out).str();
}

void write_run(const RunRecord& record, const std::filesystem::path& file, int threads) {
  write_atomically(file, [&](const std::filesystem::path& to) {
    errno = 0;
    std::ofstream out(to, std::ios::binary | std::ios::trunc);
    if (!out) throw_cannot_open(file);
    write_json(record, out, threads);
    out.close();
    if (!out) throw InputError(file.string(), "cannot write: write failed (disk full?)");
  });
}

namespace {

// Reading without the whole JSON tree in memory: a SAX handler builds the document but
// for the elements of /steps and /collisions, each built on its own, turned into the
// record at once and dropped. The tree of a record is several times its text (many
// small values: 27 times for steps of empty objects), so memory is bounded by the text
// and the record read from it, plus one step's tree. Every tree is capped in values:
// the document outside those arrays (kMaxOtherValues) and a step (what the scenario's
// vehicles and prediction points can fill, twice over). A record that passes a cap is
// refused the moment it does.
//
// Errors keep the order of a whole-tree read: a JSON syntax error first, then the
// schema, the scenario, the steps, the collisions, the outcome. A record whose steps or
// collisions come before what checks them (the scenario, the number of steps) is read a
// second time, with those known from the first.
constexpr std::size_t kMaxOtherValues = std::size_t{1} << 20;
constexpr std::size_t kMaxCollisionValues = 64;

class RecordSax {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  // `scenario` and `steps`: what a first reading found (a second one knows them up front).
  RecordSax(const Reader& rd, const std::optional<Scenario>& scenario,
            std::optional<std::size_t> steps)
      : rd_(rd), scenario_(scenario), known_steps_(steps) {}

  bool null() { return scalar(Json(nullptr)); }
  bool boolean(bool v) { return scalar(Json(v)); }
  bool number_integer(number_integer_t v) { return scalar(Json(v)); }
  bool number_unsigned(number_unsigned_t v) { return scalar(Json(v)); }
  bool number_float(number_float_t v, const string_t&) { return scalar(Json(v)); }
  bool string(string_t& v) { return scalar(Json(std::move(v))); }
  bool binary(binary_t& v) { return scalar(Json(std::move(v))); }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool key(string_t& k) {
    if (depth_ == 1) top_key_ = k;
    if (skip_depth_ > 0) return true;
    Json& top = *stack().back();
    slot_ = &top[k];
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    if (dynamic_cast<const nlohmann::detail::parse_error*>(&e) != nullptr) {
      syntax_ = fmt::format("not valid JSON (byte {}): {}", position, library_message(e));
    } else {  // e.g. a number too large for a double
      syntax_ = fmt::format("not a usable JSON document: {}", library_message(e));
    }
    return false;
  }

  // After sax_parse: the record, or the first error in the order of a whole-tree read.
  bool needs_second_reading() const { return second_reading_; }
  std::size_t steps_read() const { return steps_seen_; }
  const std::optional<Scenario>& scenario() const { return scenario_; }
  void check_before_steps() {
    if (!syntax_.empty()) throw InputError(rd_.file, syntax_);
    if (stopped_) std::rethrow_exception(stopped_);
    const auto schema = rd_.string(doc_, "", "schema");
    if (schema != kRunSchema)
      rd_.fail("/schema", fmt::format("expected \"{}\", got \"{}\"", kRunSchema, schema));
    if (scenario_error_) std::rethrow_exception(scenario_error_);
    if (!scenario_) scenario_ = rd_.scenario(rd_.field(doc_, "", "scenario"));
    (void)rd_.array(doc_, "", "steps");
    if (steps_seen_ == 0) rd_.fail("/steps", "the run has no steps");
  }
  RunRecord finish() {
    if (step_error_) std::rethrow_exception(step_error_);
    (void)rd_.array(doc_, "", "collisions");
    if (collision_error_) std::rethrow_exception(collision_error_);
    RunRecord r;
    r.scenario = std::move(*scenario_);
    r.steps = std::move(steps_);
    r.collisions = std::move(collisions_);
    const auto& o = rd_.field(doc_, "", "outcome");
    r.outcome = {rd_.number(o, "/outcome", "collision_cost"),
                 rd_.number(o, "/outcome", "halting_cost"), rd_.number(o, "/outcome", "score")};
    return r;
  }

 private:
  enum class Cut { kNone, kSteps, kCollisions };

  std::vector<Json*>& stack() { return in_unit_ ? unit_stack_ : doc_stack_; }

  // Counts a value against its tree's cap; false (the reading stops) past it.
  bool count() {
    if (skip_depth_ > 0 || (in_unit_ && skipping_unit_)) return true;
    if (in_unit_) {
      if (++unit_values_ <= unit_cap_) return true;
      const std::size_t index = cut_ == Cut::kSteps ? steps_seen_ : collisions_seen_;
      stop(InputError(
          rd_.file,
          fmt::format("{}: more than {} JSON values, more than a {} of this scenario can hold",
                      Reader::at(cut_ == Cut::kSteps ? "/steps" : "/collisions", index), unit_cap_,
                      cut_ == Cut::kSteps ? "step" : "collision")));
      return false;
    }
    if (++doc_values_ <= kMaxOtherValues) return true;
    stop(InputError(rd_.file,
                    fmt::format("/: more than {} JSON values outside /steps and /collisions",
                                kMaxOtherValues)));
    return false;
  }
  void stop(const InputError& e) { stopped_ = std::make_exception_ptr(e); }

  bool starts_unit() const { return cut_ != Cut::kNone && depth_ == 2 && !in_unit_; }

  // A new element of /steps or /collisions: built, or skipped when it cannot be read yet
  // (or an earlier one failed).
  void begin_unit() {
    in_unit_ = true;
    unit_stack_.clear();
    unit_ = Json();
    unit_values_ = 0;
    if (cut_ == Cut::kSteps) {
      if (!scenario_ || step_error_) return skip();
      const Scenario& sc = *scenario_;
      std::size_t mevs = 0;
      for (const auto& v : sc.vehicles) mevs += v.spec.kind == VehicleKind::kMev ? 1 : 0;
      // A vehicle: a dozen numbers, planned and desired trajectories and a forecast of
      // `points` [x, y] each, and the receivers that lost its broadcast.
      const std::size_t per_vehicle =
          24 + 9 * static_cast<std::size_t>(sc.prediction.points) + mevs;
      unit_cap_ = 2 * (8 + sc.vehicles.size() * (per_vehicle + 8));
    } else {
      if (!scenario_ || !steps_known() || collision_error_) return skip();
      unit_cap_ = kMaxCollisionValues;
    }
  }
  void skip() {
    if (!scenario_ || (cut_ == Cut::kCollisions && !steps_known())) second_reading_ = true;
    skipping_unit_ = true;
  }
  bool steps_known() const { return known_steps_.has_value() || steps_closed_; }
  std::size_t step_count() const { return known_steps_ ? *known_steps_ : steps_seen_; }

  Json* insert(Json&& v) {
    auto& st = stack();
    Json& root = in_unit_ ? unit_ : doc_;
    if (st.empty()) {
      root = std::move(v);
      return &root;
    }
    Json& top = *st.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    *slot_ = std::move(v);
    return slot_;
  }

  bool scalar(Json&& v) {
    if (starts_unit()) {
      begin_unit();
      if (!count()) return false;
      if (!skipping_unit_) unit_ = std::move(v);
      end_unit();
      return true;
    }
    if (!count()) return false;
    if (skip_depth_ > 0 || (in_unit_ && skipping_unit_)) return true;
    insert(std::move(v));
    return true;
  }

  bool open(Json&& container) {
    if (starts_unit()) begin_unit();
    if (!count()) return false;
    ++depth_;
    if (skip_depth_ > 0 || (in_unit_ && skipping_unit_)) {
      ++skip_depth_;
      return true;
    }
    const bool array = container.is_array();
    Json* c = insert(std::move(container));
    stack().push_back(c);
    if (depth_ == 2 && !in_unit_ && array && doc_.is_object() &&
        (top_key_ == "steps" || top_key_ == "collisions")) {
      // A repeated key replaces the earlier array, as it does in a whole tree.
      cut_ = top_key_ == "steps" ? Cut::kSteps : Cut::kCollisions;
      if (cut_ == Cut::kSteps) {
        steps_.clear();
        steps_seen_ = 0;
        steps_closed_ = false;
        step_error_ = nullptr;
      } else {
        collisions_.clear();
        collisions_seen_ = 0;
        collision_error_ = nullptr;
      }
    }
    return true;
  }

  bool close() {
    --depth_;
    if (skip_depth_ > 0) {
      --skip_depth_;
      if (skip_depth_ == 0 && in_unit_) end_unit();
      return true;
    }
    stack().pop_back();
    if (in_unit_) {
      if (unit_stack_.empty()) end_unit();
      return true;
    }
    if (depth_ == 1 && cut_ != Cut::kNone) {
      if (cut_ == Cut::kSteps) steps_closed_ = true;
      cut_ = Cut::kNone;
    } else if (depth_ == 1 && top_key_ == "scenario" && doc_.is_object() && !scenario_) {
      try {
        scenario_ = rd_.scenario(doc_["scenario"]);
      } catch (const InputError&) {
        scenario_error_ = std::current_exception();
      }
    }
    return true;
  }

  void end_unit() {
    in_unit_ = false;
    const bool skipped = skipping_unit_;
    skipping_unit_ = false;
    if (cut_ == Cut::kSteps) {
      const std::size_t index = steps_seen_++;
      if (skipped) return;
      try {
        // What the writer makes: one step per planning update and one for the start.
        const std::size_t most = static_cast<std::size_t>(scenario_->steps()) + 1;
        if (index >= most) {
          rd_.fail(
              "/steps",
              fmt::format("more steps than the {} the scenario's duration_s and dt_s make", most));
        }
        steps_.push_back(rd_.step(unit_, index, *scenario_));
      } catch (const InputError&) {
        step_error_ = std::current_exception();
      }
    } else {
      const std::size_t index = collisions_seen_++;
      if (skipped) return;
      try {
        const std::size_t n = scenario_->vehicles.size();
        if (index >= n * (n - 1) / 2) {
          rd_.fail("/collisions",
                   fmt::format("more collisions than the {} pairs of the scenario's vehicles",
                               n * (n - 1) / 2));
        }
        collisions_.push_back(rd_.collision(unit_, index, *scenario_, step_count()));
      } catch (const InputError&) {
        collision_error_ = std::current_exception();
      }
    }
    unit_ = Json();
  }

  const Reader& rd_;
  std::optional<Scenario> scenario_;
  std::optional<std::size_t> known_steps_;
  std::string syntax_;
  std::exception_ptr stopped_, scenario_error_, step_error_, collision_error_;
  bool second_reading_ = false;

  Json doc_;
  std::vector<Json*> doc_stack_;
  std::size_t doc_values_ = 0;
  Json* slot_ = nullptr;
  int depth_ = 0;
  std::string top_key_;
  Cut cut_ = Cut::kNone;

  bool in_unit_ = false;
  bool skipping_unit_ = false;
  int skip_depth_ = 0;
  Json unit_;
  std::vector<Json*> unit_stack_;
  std::size_t unit_values_ = 0;
  std::size_t unit_cap_ = 0;

  std::vector<StepRecord> steps_;
  std::size_t steps_seen_ = 0;
  bool steps_closed_ = false;
  std::vector<CollisionRecord> collisions_;
  std::size_t collisions_seen_ = 0;
};

}  // namespace

RunRecord parse_run(const std::string& text, const std::string& where) {
  const Reader rd{where};
  RecordSax first(rd, std::nullopt, std::nullopt);
  (void)Json::sax_parse(text, &first);
  first.check_before_steps();
  if (!first.needs_second_reading()) return first.finish();
  RecordSax second(rd, first.scenario(), first.steps_read());
  (void)Json::sax_parse(text, &second);
  second.check_before_steps();
  return second.finish();
}

RunRecord read_run(const std::filesystem::path& file) {
  return parse_run(read_whole_file(file, "run record"), file.string());
}

}  // namespace dvp::record
