// run.json (schema dvpsim.run/1, DESIGN.md): nlohmann::ordered_json keeps the key
// order fixed and prints doubles as the shortest text that round-trips, so one record
// always gives the same bytes.
#include <nlohmann/json.hpp>

#include "dvp/base/atomic_file.hpp"
#include "dvp/base/whole_file.hpp"
#include "dvp/sim/record.hpp"

namespace dvp::sim {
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
  return Json{
      {"id", v.id}, {"kind", to_string(v.kind)}, {"length_m", v.length_m}, {"width_m", v.width_m}};
}

Json to_json(const Scenario& sc) {
  Json weights = Json::object();
  for_each_weight(sc.weights, [&](std::string_view k, double v) { weights[std::string(k)] = v; });
  Json vehicles = Json::array();
  for (const auto& v : sc.vehicles)
    vehicles.push_back(state_fields(spec_fields(v.spec), v.initial));
  Json j{{"name", sc.name},
         {"title", sc.title},
         {"figure", sc.figure},
         {"duration_s", sc.duration_s},
         {"dt_s", sc.dt_s},
         {"seed", sc.seed},
         {"road", {{"lanes", sc.road.lanes}, {"lane_width_m", sc.road.lane_width_m}}},
         {"prediction",
          {{"points", sc.prediction.points},
           {"dt_s", sc.prediction.dt_s},
           {"decimation", sc.prediction.decimation}}},
         {"weights", weights}};
  if (sc.view) {
    j["view"] = {{"x_min_m", sc.view->x_min_m},
                 {"x_max_m", sc.view->x_max_m},
                 {"y_min_m", sc.view->y_min_m},
                 {"y_max_m", sc.view->y_max_m}};
  }
  j["vehicles"] = vehicles;
  return j;
}

Json to_json(const TrajectoryRecord& t) {
  Json points = Json::array();
  for (const auto& p : t.points) points.push_back(Json::array({p.x, p.y}));
  return Json{{"points", points}, {"cost", t.cost}};
}

// --- reading: every access names its JSON path in the error -------------------------

struct Reader {
  const std::string& file;

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(file, fmt::format("{}: {}", path, what));
  }
  const Json& field(const Json& j, const std::string& path, const char* key) const {
    if (!j.is_object()) fail(path, "expected an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(path, fmt::format("missing field '{}'", key));
    return *it;
  }
  double number(const Json& j, const std::string& path, const char* key) const {
    const auto& v = field(j, path, key);
    if (!v.is_number()) fail(path + "." + key, "expected a number");
    const double d = v.get<double>();
    if (!is_finite(d)) fail(path + "." + key, "expected a finite number");
    return d;
  }
  int integer(const Json& j, const std::string& path, const char* key) const {
    const auto& v = field(j, path, key);
    if (!v.is_number_integer()) fail(path + "." + key, "expected an integer");
    return v.get<int>();
  }
  std::string string(const Json& j, const std::string& path, const char* key) const {
    const auto& v = field(j, path, key);
    if (!v.is_string()) fail(path + "." + key, "expected a string");
    return v.get<std::string>();
  }
  const Json& array(const Json& j, const std::string& path, const char* key) const {
    const auto& v = field(j, path, key);
    if (!v.is_array()) fail(path + "." + key, "expected an array");
    return v;
  }

  VehicleSpec spec(const Json& j, const std::string& path) const {
    VehicleSpec v;
    v.id = string(j, path, "id");
    const auto kind = string(j, path, "kind");
    if (kind == "mev")
      v.kind = VehicleKind::kMev;
    else if (kind == "hdv")
      v.kind = VehicleKind::kHdv;
    else
      fail(path + ".kind", fmt::format("expected \"mev\" or \"hdv\", got \"{}\"", kind));
    v.length_m = number(j, path, "length_m");
    v.width_m = number(j, path, "width_m");
    if (!(v.length_m > 0 && v.width_m > 0)) fail(path, "length_m and width_m must be > 0");
    return v;
  }
  VehicleState state(const Json& j, const std::string& path) const {
    return {number(j, path, "x"),     number(j, path, "y"),     number(j, path, "heading"),
            number(j, path, "speed"), number(j, path, "accel"), number(j, path, "yaw_rate")};
  }
  TrajectoryRecord trajectory(const Json& j, const std::string& path) const {
    TrajectoryRecord t;
    t.cost = number(j, path, "cost");
    const auto& pts = array(j, path, "points");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto& p = pts[i];
      const auto pp = fmt::format("{}.points[{}]", path, i);
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        fail(pp, "expected [x, y]");
      t.points.push_back({p[0].get<double>(), p[1].get<double>()});
      if (!is_finite(t.points.back().x) || !is_finite(t.points.back().y))
        fail(pp, "expected finite numbers");
    }
    return t;
  }

  Scenario scenario(const Json& j) const {
    const std::string path = "scenario";
    Scenario sc;
    sc.name = string(j, path, "name");
    sc.title = string(j, path, "title");
    sc.figure = string(j, path, "figure");
    sc.duration_s = number(j, path, "duration_s");
    sc.dt_s = number(j, path, "dt_s");
    const auto& seed = field(j, path, "seed");
    if (!seed.is_number_unsigned()) fail(path + ".seed", "expected an unsigned integer");
    sc.seed = seed.get<std::uint64_t>();
    const auto& road = field(j, path, "road");
    sc.road.lanes = integer(road, path + ".road", "lanes");
    sc.road.lane_width_m = number(road, path + ".road", "lane_width_m");
    const auto& pred = field(j, path, "prediction");
    sc.prediction.points = integer(pred, path + ".prediction", "points");
    sc.prediction.dt_s = number(pred, path + ".prediction", "dt_s");
    sc.prediction.decimation = integer(pred, path + ".prediction", "decimation");
    if (sc.road.lanes < 1 || !(sc.road.lane_width_m > 0) || !(sc.dt_s > 0) ||
        sc.prediction.points < 1 || !(sc.prediction.dt_s > 0) || sc.prediction.decimation < 1) {
      fail(path, "road, dt_s and prediction must be positive");
    }
    const auto& w = field(j, path, "weights");
    for_each_weight(sc.weights, [&](std::string_view k, double& v) {
      v = number(w, path + ".weights", std::string(k).c_str());
    });
    if (j.contains("view")) {
      const auto& v = j["view"];
      sc.view = View{number(v, path + ".view", "x_min_m"), number(v, path + ".view", "x_max_m"),
                     number(v, path + ".view", "y_min_m"), number(v, path + ".view", "y_max_m")};
    }
    const auto& vs = array(j, path, "vehicles");
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const auto vp = fmt::format("{}.vehicles[{}]", path, i);
      sc.vehicles.push_back({spec(vs[i], vp), state(vs[i], vp)});
    }
    return sc;
  }
};

}  // namespace

std::string to_json_text(const RunRecord& r) {
  const auto& sc = r.scenario;
  Json steps = Json::array();
  for (const auto& st : r.steps) {
    Json vehicles = Json::array();
    for (const auto& v : st.vehicles) {
      Json j = state_fields(spec_fields(v.spec), v.state);
      j["collided"] = v.collided;
      if (v.planned) j["planned"] = to_json(*v.planned);
      if (v.desired) j["desired"] = to_json(*v.desired);
      if (v.spec.kind == VehicleKind::kMev) j["importance"] = v.importance;
      vehicles.push_back(std::move(j));
    }
    steps.push_back(Json{{"step", st.step}, {"t_s", st.t_s}, {"vehicles", vehicles}});
  }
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
               {"steps", steps},
               {"collisions", collisions},
               {"outcome",
                {{"collision_cost", r.outcome.collision_cost},
                 {"halting_cost", r.outcome.halting_cost},
                 {"score", r.outcome.score}}}};
  return j.dump(1) + "\n";
}

void write_run(const RunRecord& record, const std::filesystem::path& file) {
  write_file_atomically(file, to_json_text(record));
}

RunRecord parse_run(const std::string& text, const std::string& where) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(where, fmt::format("not valid JSON (byte {}): {}", e.byte, e.what()));
  }
  const Reader rd{where};
  const auto schema = rd.string(j, "(top)", "schema");
  if (schema != kRunSchema)
    rd.fail("schema", fmt::format("expected \"{}\", got \"{}\"", kRunSchema, schema));
  RunRecord r;
  r.scenario = rd.scenario(rd.field(j, "(top)", "scenario"));
  const auto& steps = rd.array(j, "(top)", "steps");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const auto sp = fmt::format("steps[{}]", i);
    StepRecord st;
    st.step = rd.integer(steps[i], sp, "step");
    st.t_s = rd.number(steps[i], sp, "t_s");
    const auto& vs = rd.array(steps[i], sp, "vehicles");
    for (std::size_t k = 0; k < vs.size(); ++k) {
      const auto vp = fmt::format("{}.vehicles[{}]", sp, k);
      VehicleRecord v;
      v.spec = rd.spec(vs[k], vp);
      v.state = rd.state(vs[k], vp);
      const auto& collided = rd.field(vs[k], vp, "collided");
      if (!collided.is_boolean()) rd.fail(vp + ".collided", "expected true or false");
      v.collided = collided.get<bool>();
      if (vs[k].contains("planned")) v.planned = rd.trajectory(vs[k]["planned"], vp + ".planned");
      if (vs[k].contains("desired")) v.desired = rd.trajectory(vs[k]["desired"], vp + ".desired");
      if (v.spec.kind == VehicleKind::kMev) v.importance = rd.number(vs[k], vp, "importance");
      st.vehicles.push_back(std::move(v));
    }
    r.steps.push_back(std::move(st));
  }
  const auto& cs = rd.array(j, "(top)", "collisions");
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const auto cp = fmt::format("collisions[{}]", i);
    r.collisions.push_back({rd.integer(cs[i], cp, "step"), rd.string(cs[i], cp, "a"),
                            rd.string(cs[i], cp, "b"), rd.number(cs[i], cp, "cost")});
  }
  const auto& o = rd.field(j, "(top)", "outcome");
  r.outcome = {rd.number(o, "outcome", "collision_cost"), rd.number(o, "outcome", "halting_cost"),
               rd.number(o, "outcome", "score")};
  return r;
}

RunRecord read_run(const std::filesystem::path& file) {
  return parse_run(read_whole_file(file, "run record"), file.string());
}

}  // namespace dvp::sim
