// `dvp import commonroad`: commonroad_xml.cpp reads the file, commonroad_road.cpp finds
// the road; this places the vehicles on it and writes the scenario file.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "commonroad_model.hpp"
#include "commonroad_road.hpp"
#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/record/commonroad.hpp"
#include "dvp/record/limits.hpp"
#include "toml_write.hpp"

namespace dvp::record {
namespace {

using commonroad::Vec2;
using detail::toml_float;
using detail::toml_string;
namespace lim = limits;

// CommonRoad's default vehicle parameters (vehicle 2, a BMW 320i): the planning problem
// gives no size.
constexpr double kEgoLengthM = 4.508, kEgoWidthM = 1.610;

// Obstacle types that are not road users.
bool road_user(const std::string& type) {
  return type != "roadBoundary" && type != "building" && type != "pillar" && type != "median_strip";
}

// Road coordinates to a micrometre: the files carry 0.1 mm at best, and short numbers
// keep the scenario file readable.
double rounded(double v) { return std::round(v * 1e6) / 1e6; }

struct Placed {
  std::string id;
  bool mev = false;
  bool omit = false;
  double length_m = 0.0, width_m = 0.0;
  VehicleState initial;
  std::optional<RecordedTrack> track;  // dynamic obstacles
};

// The MEVs --mev asks for: the planning problems' vehicles, and every dynamic obstacle
// ("all") or those listed.
struct MevChoice {
  bool none = false, all = false;
  std::set<std::string> ids;
};

MevChoice parse_mev(const std::string& text) {
  MevChoice c;
  if (text == "ego") return c;
  if (text == "none") return c.none = true, c;
  if (text == "all") return c.all = true, c;
  std::stringstream in(text);
  for (std::string id; std::getline(in, id, ',');) {
    if (id.empty())
      throw InputError("--mev", fmt::format("'{}' has an empty id", escape_control(text)));
    if (id != "ego") c.ids.insert(id);
  }
  if (c.ids.empty() && text != "ego")
    throw InputError("--mev", "expected ego, all, none or a list of obstacle ids");
  return c;
}

std::string vehicle_toml(const Placed& v) {
  std::string t = fmt::format("\n[[vehicles]]\nid = {}\nkind = \"{}\"\n", toml_string(v.id),
                              v.mev ? "mev" : "hdv");
  if (v.omit) t += "omit = true\n";
  t += fmt::format("length_m = {}\nwidth_m = {}\n", toml_float(v.length_m), toml_float(v.width_m));
  if (!v.track) {
    t += fmt::format("x = {}\ny = {}\nheading = {}\nspeed = {}\n", toml_float(v.initial.x),
                     toml_float(v.initial.y), toml_float(v.initial.heading),
                     toml_float(v.initial.speed));
    return t;
  }
  return t + detail::track_toml(*v.track);
}

// Places the file's vehicles on the road (ego at x = 0), counting what it leaves out.
class Placer {
 public:
  Placer(const commonroad::File& file, const commonroad::Section& road, const MevChoice& choice,
         const std::string& where, CommonRoadSummary& sum)
      : file_(file),
        road_(road),
        choice_(choice),
        where_(where),
        sum_(sum),
        x0_(road.to_road(file.problems.front().initial.position).x),
        y_max_(road.lanes * road.lane_width_m) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_, what); }

  // A state in road coordinates, with what is wrong with it named.
  VehicleState on_road(const commonroad::State& s, const std::string& what) const {
    const Vec2 p = road_.to_road(s.position);
    if (s.speed < 0)
      fail(
          fmt::format("{}: velocity {} is negative (reversing cannot be replayed)", what, s.speed));
    return VehicleState{rounded(p.x - x0_),
                        rounded(p.y),
                        rounded(commonroad::wrapped(s.heading - road_.heading)),
                        s.speed,
                        0.0,
                        0.0};
  }

  // The planning problems' vehicles, the first as "ego".
  void problems(std::vector<Placed>& placed) const {
    for (std::size_t i = 0; i < file_.problems.size(); ++i) {
      const auto& p = file_.problems[i];
      Placed v{i == 0 ? "ego" : "ego_" + p.id,
               true,
               choice_.none,
               kEgoLengthM,
               kEgoWidthM,
               on_road(p.initial, fmt::format("planning problem {}", p.id)),
               std::nullopt};
      if (i > 0 && off_section(v.initial)) {
        ++sum_.off_section;
        continue;
      }
      placed.push_back(v);
    }
  }

  // The road users among the obstacles: dynamic ones replayed (or MEVs, as --mev asks),
  // static ones standing. Returns the last sample time of any replayed track.
  double obstacles(std::vector<Placed>& placed, std::set<std::string>& dynamic_ids) const {
    double last_t = 0.0;
    for (const auto& o : file_.obstacles) {
      const std::string what = fmt::format("obstacle {}", o.id);
      if (!road_user(o.type)) {
        ++sum_.not_vehicles;
        continue;
      }
      if (o.states.front().step != 0) {  // dvpsim's vehicles are all there from t = 0
        ++sum_.late;
        continue;
      }
      const VehicleState start = on_road(o.states.front(), what);
      if (off_section(start)) {
        ++sum_.off_section;
        continue;
      }
      if (!lim::kLengthM.contains(o.length_m) || !lim::kWidthM.contains(o.width_m))
        fail(fmt::format(
            "{}: {} x {} m is outside the vehicle sizes dvpsim takes ({}..{} x {}..{} m)", what,
            o.length_m, o.width_m, lim::kLengthM.min, lim::kLengthM.max, lim::kWidthM.min,
            lim::kWidthM.max));
      Placed v{o.id, false, false, o.length_m, o.width_m, start, std::nullopt};
      if (o.dynamic) {
        dynamic_ids.insert(o.id);
        v.track = replayed(o, start, what);
        last_t = std::max(last_t, v.track->samples.back().t_s);
        v.mev = choice_.all || choice_.ids.count(o.id);
        ++(v.mev ? sum_.mevs : sum_.replayed);
      } else {  // a track of one sample at rest: stationary, and may straddle an edge line
                // as recorded
        v.initial.speed = 0.0;
        v.track = RecordedTrack{{{0.0, start.x, start.y, start.heading, 0.0}}};
        ++sum_.stationary;
      }
      placed.push_back(std::move(v));
    }
    return last_t;
  }

 private:
  bool off_section(const VehicleState& s) const { return s.y < 0 || s.y > y_max_; }

  // A dynamic obstacle's states as a recorded track.
  RecordedTrack replayed(const commonroad::Obstacle& o, const VehicleState& start,
                         const std::string& what) const {
    if (std::abs(start.heading) > std::numbers::pi / 2 && start.speed > 0.5)
      fail(
          fmt::format("oncoming traffic cannot be represented: {} drives against the lanes", what));
    RecordedTrack track;
    for (std::size_t k = 0; k < o.states.size(); ++k) {
      const VehicleState s = on_road(o.states[k], fmt::format("{} state {}", what, k));
      track.samples.push_back({std::round(o.states[k].step * file_.time_step_s * 1e9) / 1e9, s.x,
                               s.y, s.heading, s.speed});
    }
    std::size_t bad = 0;
    if (auto problem = track_problem(track, bad); !problem.empty())
      fail(fmt::format("{}: its trajectory {}", what, problem));
    return track;
  }

  const commonroad::File& file_;
  const commonroad::Section& road_;
  const MevChoice& choice_;
  const std::string& where_;
  CommonRoadSummary& sum_;
  double x0_, y_max_;
};

// The scenario file: a header saying where it comes from and what it left out, the
// road, the vehicles.
std::string scenario_toml(const commonroad::File& file, const commonroad::Section& road,
                          const CommonRoadSummary& sum, const std::vector<Placed>& placed,
                          const std::string& where, std::string name) {
  // Steps that meet every sample time (the paper's 40 ms, or the largest step below it
  // that divides timeStepSize).
  const double dt = file.time_step_s;
  const double step = dt / std::ceil(dt / 0.04 - 1e-9);
  if (name.empty()) name = file.benchmark_id.empty() ? "commonroad" : file.benchmark_id;
  std::string t;
  t += fmt::format(
      "# Converted by `dvp import commonroad` from {} (CommonRoad {}, timeStepSize {} s).\n",
      escape_control(where), file.version, dt);
  t += fmt::format(
      "# Road: the straight section of {} lanes holding the planning problem, {:.1f} m long, "
      "rotated\n"
      "# by {:.6f} rad onto +x; every lanelet boundary within {:.2f} m of these lanes.\n",
      road.lanes, road.length_m, -road.heading, road.boundary_offset_m);
  t += fmt::format(
      "# Left out: {} obstacles off the section, {} appearing after t = 0, {} not road users.\n",
      sum.off_section, sum.late, sum.not_vehicles);
  t += "# Weights and [prediction] are the defaults (scenarios/weights.toml).\n";
  t += fmt::format("name = {}\n", toml_string(escape_control(name)));
  t += fmt::format("title = {}\n", toml_string(fmt::format("CommonRoad {}", escape_control(name))));
  t += fmt::format("duration_s = {}\ndt_s = {}\n", toml_float(sum.duration_s), toml_float(step));
  t += fmt::format("\n[road]\nlanes = {}\nlane_width_m = {}\n", road.lanes,
                   toml_float(rounded(road.lane_width_m)));
  for (const auto& v : placed) t += vehicle_toml(v);
  return t;
}

}  // namespace

ImportedCommonRoad import_commonroad(const std::string& xml_text, const std::string& where,
                                     const CommonRoadOptions& options) {
  const MevChoice choice = parse_mev(options.mev);
  const commonroad::File file = commonroad::parse_xml(xml_text, where);
  if (file.problems.empty())
    throw InputError(where,
                     "no planning problem: its initial state is what finds the road and the MEV");
  const auto& ego = file.problems.front().initial;
  const commonroad::Section road = commonroad::find_section(file, ego.position, ego.heading, where);

  ImportedCommonRoad out;
  CommonRoadSummary& sum = out.summary;
  sum.version = file.version;
  sum.time_step_s = file.time_step_s;
  sum.lanes = road.lanes;
  sum.lane_width_m = road.lane_width_m;
  sum.boundary_offset_m = road.boundary_offset_m;
  sum.section_length_m = road.length_m;

  const Placer placer(file, road, choice, where, sum);
  std::vector<Placed> placed;
  placer.problems(placed);
  std::set<std::string> dynamic_ids;
  const double last_t = placer.obstacles(placed, dynamic_ids);
  for (const auto& id : choice.ids) {
    if (!dynamic_ids.count(id))
      throw InputError("--mev", fmt::format("{} has no dynamic obstacle '{}' on the imported road",
                                            where, escape_control(id)));
  }
  for (const auto& v : placed) sum.mevs += v.mev && !v.track && !v.omit ? 1 : 0;
  sum.duration_s = options.duration_s.value_or(last_t > 0.0 ? last_t : 6.0);
  if (!lim::kDurationS.contains(sum.duration_s))
    placer.fail(fmt::format("the recording lasts {} s, outside {}..{} s: give --duration",
                            sum.duration_s, lim::kDurationS.min, lim::kDurationS.max));
  std::string t = scenario_toml(file, road, sum, placed, where, options.name);
  out.scenario = parse_scenario_text(t, fmt::format("{} (converted)", where));
  out.toml_text = std::move(t);
  return out;
}

}  // namespace dvp::record
