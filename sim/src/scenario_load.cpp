// Scenario files (scenarios/*.toml): parsed with toml++, validated at the boundary
// (DESIGN.md "errors in tiers"); every problem is one InputError "FILE:LINE:COL: ...".
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "dvp/sim/geometry.hpp"
#include "dvp/sim/scenario.hpp"
#include "toml_util.hpp"

namespace dvp::sim {
namespace {

using detail::fail_at;
using detail::require_integer;
using detail::require_number;
using detail::require_string;
using detail::require_table;

// Visits each key of `table`; a key without a handler is an error, so a typo is never
// silently ignored.
using Handlers = std::map<std::string, std::function<void(const toml::node&)>, std::less<>>;
void visit_keys(const toml::table& table, const std::string& file, const std::string& context,
                const Handlers& handlers) {
  for (const auto& [key, node] : table) {
    const auto it = handlers.find(key.str());
    if (it == handlers.end()) {
      fail_at(file, node, fmt::format("unknown key '{}' in {}", key.str(), context));
    }
    it->second(node);
  }
}

void require_positive(const toml::node& node, const std::string& file, const std::string& key,
                      double v) {
  if (!(v > 0.0)) fail_at(file, node, fmt::format("'{}' must be > 0, got {}", key, v));
}

struct VehicleInput {
  VehicleSetup setup;
  std::optional<int> lane;
  std::optional<double> y;
  const toml::node* node = nullptr;
};

VehicleInput parse_vehicle(const toml::table& t, const std::string& file) {
  VehicleInput v;
  v.node = &t;
  bool has_id = false, has_kind = false, has_x = false, has_speed = false;
  auto& spec = v.setup.spec;
  auto& s = v.setup.initial;
  auto number = [&](double& out, const char* key, bool positive = false) {
    return [&out, &file, key, positive](const toml::node& n) {
      out = require_number(n, file, key);
      if (positive) require_positive(n, file, key, out);
    };
  };
  visit_keys(t, file, "[[vehicles]]",
             {
                 {"id",
                  [&](const toml::node& n) {
                    spec.id = require_string(n, file, "id");
                    has_id = true;
                    if (spec.id.empty()) fail_at(file, n, "'id' must not be empty");
                  }},
                 {"kind",
                  [&](const toml::node& n) {
                    const auto k = require_string(n, file, "kind");
                    if (k == "mev")
                      spec.kind = VehicleKind::kMev;
                    else if (k == "hdv")
                      spec.kind = VehicleKind::kHdv;
                    else
                      fail_at(file, n,
                              fmt::format("'kind' must be \"mev\" or \"hdv\", got \"{}\"", k));
                    has_kind = true;
                  }},
                 {"lane",
                  [&](const toml::node& n) {
                    v.lane = static_cast<int>(require_integer(n, file, "lane"));
                  }},
                 {"y", [&](const toml::node& n) { v.y = require_number(n, file, "y"); }},
                 {"x",
                  [&](const toml::node& n) {
                    s.x = require_number(n, file, "x");
                    has_x = true;
                  }},
                 {"speed",
                  [&](const toml::node& n) {
                    s.speed = require_number(n, file, "speed");
                    has_speed = true;
                    if (s.speed < 0.0)
                      fail_at(file, n, fmt::format("'speed' must be >= 0, got {}", s.speed));
                  }},
                 {"heading", number(s.heading, "heading")},
                 {"accel", number(s.accel, "accel")},
                 {"yaw_rate", number(s.yaw_rate, "yaw_rate")},
                 {"length_m", number(spec.length_m, "length_m", true)},
                 {"width_m", number(spec.width_m, "width_m", true)},
             });
  if (!has_id) fail_at(file, t, "vehicle needs an 'id'");
  if (!has_kind)
    fail_at(file, t, fmt::format("vehicle '{}' needs a 'kind' (\"mev\" or \"hdv\")", spec.id));
  if (!has_x) fail_at(file, t, fmt::format("vehicle '{}' needs an 'x'", spec.id));
  if (!has_speed) fail_at(file, t, fmt::format("vehicle '{}' needs a 'speed'", spec.id));
  if (v.lane.has_value() == v.y.has_value()) {
    fail_at(file, t, fmt::format("vehicle '{}' needs exactly one of 'lane' or 'y'", spec.id));
  }
  return v;
}

OrientedBox box_of(const VehicleSetup& v) {
  return {{v.initial.x, v.initial.y}, v.initial.heading, v.spec.length_m / 2, v.spec.width_m / 2};
}

Scenario parse_scenario(const toml::table& root, const std::string& file,
                        const Weights& base_weights) {
  Scenario sc;
  sc.weights = base_weights;
  bool has_name = false, has_duration = false, has_road = false, has_vehicles = false;
  std::vector<VehicleInput> inputs;
  visit_keys(
      root, file, "the scenario",
      {
          {"name",
           [&](const toml::node& n) {
             sc.name = require_string(n, file, "name");
             has_name = true;
           }},
          {"title", [&](const toml::node& n) { sc.title = require_string(n, file, "title"); }},
          {"figure", [&](const toml::node& n) { sc.figure = require_string(n, file, "figure"); }},
          {"duration_s",
           [&](const toml::node& n) {
             sc.duration_s = require_number(n, file, "duration_s");
             require_positive(n, file, "duration_s", sc.duration_s);
             has_duration = true;
           }},
          {"dt_s",
           [&](const toml::node& n) {
             sc.dt_s = require_number(n, file, "dt_s");
             require_positive(n, file, "dt_s", sc.dt_s);
           }},
          {"seed",
           [&](const toml::node& n) {
             const auto s = require_integer(n, file, "seed");
             if (s < 0) fail_at(file, n, "'seed' must be >= 0");
             sc.seed = static_cast<std::uint64_t>(s);
           }},
          {"road",
           [&](const toml::node& n) {
             has_road = true;
             visit_keys(require_table(n, file, "road"), file, "[road]",
                        {
                            {"lanes",
                             [&](const toml::node& m) {
                               const auto l = require_integer(m, file, "lanes");
                               if (l < 1 || l > 64)
                                 fail_at(file, m, fmt::format("'lanes' must be 1..64, got {}", l));
                               sc.road.lanes = static_cast<int>(l);
                             }},
                            {"lane_width_m",
                             [&](const toml::node& m) {
                               sc.road.lane_width_m = require_number(m, file, "lane_width_m");
                               require_positive(m, file, "lane_width_m", sc.road.lane_width_m);
                             }},
                        });
           }},
          {"prediction",
           [&](const toml::node& n) {
             visit_keys(
                 require_table(n, file, "prediction"), file, "[prediction]",
                 {
                     {"points",
                      [&](const toml::node& m) {
                        const auto p = require_integer(m, file, "points");
                        if (p < 1 || p > 1000)
                          fail_at(file, m, fmt::format("'points' must be 1..1000, got {}", p));
                        sc.prediction.points = static_cast<int>(p);
                      }},
                     {"dt_s",
                      [&](const toml::node& m) {
                        sc.prediction.dt_s = require_number(m, file, "dt_s");
                        require_positive(m, file, "dt_s", sc.prediction.dt_s);
                      }},
                     {"decimation",
                      [&](const toml::node& m) {
                        const auto d = require_integer(m, file, "decimation");
                        if (d < 1 || d > 1000)
                          fail_at(file, m, fmt::format("'decimation' must be 1..1000, got {}", d));
                        sc.prediction.decimation = static_cast<int>(d);
                      }},
                 });
           }},
          {"weights",
           [&](const toml::node& n) {
             sc.weights = apply_weights_table(require_table(n, file, "weights"), file, sc.weights);
           }},
          {"view",
           [&](const toml::node& n) {
             View v;
             int seen = 0;
             visit_keys(require_table(n, file, "view"), file, "[view]",
                        {
                            {"x_min_m",
                             [&](const toml::node& m) {
                               v.x_min_m = require_number(m, file, "x_min_m");
                               ++seen;
                             }},
                            {"x_max_m",
                             [&](const toml::node& m) {
                               v.x_max_m = require_number(m, file, "x_max_m");
                               ++seen;
                             }},
                            {"y_min_m",
                             [&](const toml::node& m) {
                               v.y_min_m = require_number(m, file, "y_min_m");
                               ++seen;
                             }},
                            {"y_max_m",
                             [&](const toml::node& m) {
                               v.y_max_m = require_number(m, file, "y_max_m");
                               ++seen;
                             }},
                        });
             if (seen != 4) fail_at(file, n, "[view] needs x_min_m, x_max_m, y_min_m and y_max_m");
             if (!(v.x_max_m > v.x_min_m) || !(v.y_max_m > v.y_min_m))
               fail_at(file, n, "[view] must have x_max_m > x_min_m and y_max_m > y_min_m");
             sc.view = v;
           }},
          {"vehicles",
           [&](const toml::node& n) {
             const auto* arr = n.as_array();
             if (!arr) fail_at(file, n, "'vehicles' must be an array of tables ([[vehicles]])");
             for (const auto& e : *arr)
               inputs.push_back(parse_vehicle(require_table(e, file, "vehicles"), file));
             has_vehicles = true;
           }},
      });
  if (!has_name) throw InputError(file, "missing 'name'");
  if (sc.name.empty()) throw InputError(file, "'name' must not be empty");
  if (!has_duration) throw InputError(file, "missing 'duration_s'");
  if (!has_road) throw InputError(file, "missing [road] table");
  if (!has_vehicles || inputs.empty())
    throw InputError(file, "no vehicles: add at least one [[vehicles]] table");

  std::set<std::string> ids;
  for (auto& in : inputs) {
    auto& v = in.setup;
    if (!ids.insert(v.spec.id).second)
      fail_at(file, *in.node, fmt::format("duplicate vehicle id '{}'", v.spec.id));
    if (in.lane) {
      if (*in.lane < 0 || *in.lane >= sc.road.lanes) {
        fail_at(file, *in.node,
                fmt::format("vehicle '{}': lane {} is not on a {}-lane road (lanes are 0..{})",
                            v.spec.id, *in.lane, sc.road.lanes, sc.road.lanes - 1));
      }
      v.initial.y = sc.road.lane_centre_m(*in.lane);
    } else {
      v.initial.y = *in.y;
    }
    const double half_w = v.spec.width_m / 2;
    if (v.initial.y - half_w < sc.road.y_min_m() - 1e-9 ||
        v.initial.y + half_w > sc.road.y_max_m() + 1e-9) {
      fail_at(file, *in.node,
              fmt::format(
                  "vehicle '{}' is off the road: y = {} with width {} on a road from y = {} to {}",
                  v.spec.id, v.initial.y, v.spec.width_m, sc.road.y_min_m(), sc.road.y_max_m()));
    }
    sc.vehicles.push_back(v);
  }
  for (std::size_t i = 0; i < sc.vehicles.size(); ++i) {
    for (std::size_t j = i + 1; j < sc.vehicles.size(); ++j) {
      if (boxes_overlap(box_of(sc.vehicles[i]), box_of(sc.vehicles[j]))) {
        fail_at(file, *inputs[j].node,
                fmt::format("vehicles '{}' and '{}' overlap at t = 0", sc.vehicles[i].spec.id,
                            sc.vehicles[j].spec.id));
      }
    }
  }
  if (sc.steps() < 1)
    throw InputError(file, fmt::format("duration_s {} is shorter than one step of {} s",
                                       sc.duration_s, sc.dt_s));
  return sc;
}

}  // namespace

int Scenario::steps() const { return static_cast<int>(std::lround(duration_s / dt_s)); }

Scenario load_scenario(const std::filesystem::path& file, const Weights& base_weights) {
  return parse_scenario_text(read_whole_file(file, "scenario file"), file.string(), base_weights);
}

Scenario parse_scenario_text(const std::string& toml_text, const std::string& where,
                             const Weights& base_weights) {
  return parse_scenario(parse_toml(toml_text, where), where, base_weights);
}

}  // namespace dvp::sim
