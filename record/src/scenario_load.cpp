// Scenario files (scenarios/*.toml): parsed with toml++, validated at the boundary
// (docs/design.md#errors-and-outputs); every problem is one InputError "FILE:LINE:COL: ...".
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "dvp/base/whole_file.hpp"
#include "dvp/record/geometry.hpp"
#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"
#include "overrides.hpp"
#include "toml_util.hpp"

namespace dvp::record {
namespace {

using detail::fail_at;
using detail::require_in;
using detail::require_int_in;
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

// Handlers that read `key` into `out`, inside `range` (its unit in the message).
using Handler = Handlers::mapped_type;
Handler number_key(double& out, const std::string& file, const char* key, limits::Range range,
                   const char* unit) {
  return [&out, &file, key, range, unit](const toml::node& n) {
    out = require_in(n, file, key, range, unit);
  };
}
Handler integer_key(int& out, const std::string& file, const char* key, limits::Range range) {
  return
      [&out, &file, key, range](const toml::node& n) { out = require_int_in(n, file, key, range); };
}

namespace lim = limits;

struct VehicleInput {
  VehicleSetup setup;
  std::optional<int> lane;
  std::optional<double> y;
  const toml::node* node = nullptr;
  bool omit = false;  // `omit = true`: left out of the scenario (a sweep's variant without it)
};

// `track = { t_s = [...], x = [...], y = [...], heading = [...], speed = [...] }`: one
// column per key, all of the same length.
RecordedTrack parse_track_table(const toml::table& t, const std::string& file,
                                const std::string& id) {
  constexpr std::array<const char*, 5> kColumns{"t_s", "x", "y", "heading", "speed"};
  std::array<const toml::array*, 5> columns{};
  for (const auto& [key, node] : t) {
    const auto it = std::find(kColumns.begin(), kColumns.end(), key.str());
    if (it == kColumns.end())
      fail_at(file, node,
              fmt::format(
                  "vehicle '{}': unknown key '{}' in 'track' (its keys: t_s, x, y, heading, speed)",
                  id, key.str()));
    const auto* arr = node.as_array();
    if (!arr)
      fail_at(file, node,
              fmt::format("vehicle '{}': track '{}' must be an array of numbers", id, key.str()));
    if (static_cast<double>(arr->size()) > lim::kTrackSamples.max)
      fail_at(file, node,
              fmt::format("vehicle '{}': track '{}' has {} samples, more than the limit of {}", id,
                          key.str(), arr->size(), lim::kTrackSamples.max));
    columns[static_cast<std::size_t>(it - kColumns.begin())] = arr;
  }
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    if (!columns[c])
      fail_at(file, t, fmt::format("vehicle '{}': 'track' needs '{}'", id, kColumns[c]));
    if (columns[c]->size() != columns[0]->size())
      fail_at(file, *columns[c],
              fmt::format("vehicle '{}': track '{}' has {} samples, 't_s' has {}", id, kColumns[c],
                          columns[c]->size(), columns[0]->size()));
  }
  RecordedTrack track;
  track.samples.resize(columns[0]->size());
  for (std::size_t i = 0; i < track.samples.size(); ++i) {
    auto& p = track.samples[i];
    double* fields[] = {&p.t_s, &p.x, &p.y, &p.heading, &p.speed};
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      const toml::node& n = *columns[c]->get(i);
      *fields[c] = require_number(n, file, fmt::format("track.{}", kColumns[c]));
    }
  }
  std::size_t sample = 0;
  if (auto problem = track_problem(track, sample); !problem.empty()) {
    const toml::node* at =
        track.samples.empty() ? static_cast<const toml::node*>(&t) : columns[0]->get(sample);
    fail_at(file, *at, fmt::format("vehicle '{}': track {}", id, problem));
  }
  return track;
}

// `track = "FILE.csv"`: a CSV beside the scenario (a path relative to its folder).
RecordedTrack read_track_csv(const toml::node& n, const std::string& file, const std::string& id) {
  const auto name = require_string(n, file, "track");
  if (name.empty()) fail_at(file, n, fmt::format("vehicle '{}': 'track' must name a CSV file", id));
  const std::filesystem::path csv = std::filesystem::path(file).parent_path() / name;
  RecordedTrack track = parse_track_csv(read_whole_file(csv, "track CSV"), csv.string());
  std::size_t sample = 0;
  if (auto problem = track_problem(track, sample); !problem.empty())
    throw InputError(csv.string(), problem);
  return track;
}

// What a [[vehicles]] table gave, beyond the values it set.
struct VehicleKeys {
  bool id = false, kind = false, x = false, speed = false;
  const toml::node* mode = nullptr;
  const toml::node* track = nullptr;
  std::vector<std::string> state_keys;  // the initial state's keys given, refused with a track
};

// Reads each key of a [[vehicles]] table into `v`, refusing unknown keys and bad values.
VehicleKeys read_vehicle_keys(const toml::table& t, const std::string& file, VehicleInput& v) {
  VehicleKeys seen;
  auto& spec = v.setup.spec;
  auto& s = v.setup.initial;
  // A handler that reads `key` into `out`, inside `range`.
  auto number = [&file, &seen](double& out, const char* key, lim::Range range, const char* unit) {
    return [&out, &file, &seen, key, range, unit](const toml::node& n) {
      out = require_in(n, file, key, range, unit);
      if (std::string_view(key) != "length_m" && std::string_view(key) != "width_m")
        seen.state_keys.emplace_back(key);
    };
  };
  visit_keys(
      t, file, "[[vehicles]]",
      {
          {"id",
           [&](const toml::node& n) {
             spec.id = require_string(n, file, "id");
             seen.id = true;
             if (spec.id.empty()) fail_at(file, n, "'id' must not be empty");
           }},
          {"kind",
           [&](const toml::node& n) {
             const auto k = require_string(n, file, "kind");
             const auto kind = kind_named(k);
             if (!kind)
               fail_at(file, n, fmt::format("'kind' must be \"mev\" or \"hdv\", got \"{}\"", k));
             spec.kind = *kind;
             seen.kind = true;
           }},
          {"mode",
           [&](const toml::node& n) {
             const auto m = require_string(n, file, "mode");
             const auto mode = mode_named(m);
             if (!mode)
               fail_at(file, n,
                       fmt::format(
                           "'mode' must be \"cooperative\" or \"non_cooperative\", got \"{}\"", m));
             spec.mode = *mode;
             seen.mode = &n;
           }},
          // Checked against the road's lanes once the whole file is read.
          {"lane",
           [&](const toml::node& n) {
             v.lane = require_int_in(n, file, "lane", lim::kLaneIndex);
             seen.state_keys.emplace_back("lane");
           }},
          {"y",
           [&](const toml::node& n) {
             v.y = require_in(n, file, "y", lim::kPositionXM, " m");
             seen.state_keys.emplace_back("y");
           }},
          {"x",
           [&](const toml::node& n) {
             s.x = require_in(n, file, "x", lim::kPositionXM, " m");
             seen.x = true;
             seen.state_keys.emplace_back("x");
           }},
          {"speed",
           [&](const toml::node& n) {
             s.speed = require_in(n, file, "speed", lim::kSpeedMps, " m/s");
             seen.speed = true;
             seen.state_keys.emplace_back("speed");
           }},
          // Read once the id is known, so its errors can name the vehicle.
          {"track", [&](const toml::node& n) { seen.track = &n; }},
          {"omit",
           [&](const toml::node& n) {
             const auto b = n.value_exact<bool>();
             if (!b) fail_at(file, n, "'omit' must be true or false");
             v.omit = *b;
           }},
          {"heading", number(s.heading, "heading", lim::kHeadingRad, " rad")},
          {"accel", number(s.accel, "accel", lim::kAccelMps2, " m/s^2")},
          {"yaw_rate", number(s.yaw_rate, "yaw_rate", lim::kYawRateRadps, " rad/s")},
          {"length_m", number(spec.length_m, "length_m", lim::kLengthM, " m")},
          {"width_m", number(spec.width_m, "width_m", lim::kWidthM, " m")},
      });
  return seen;
}

VehicleInput parse_vehicle(const toml::table& t, const std::string& file) {
  VehicleInput v;
  v.node = &t;
  const VehicleKeys seen = read_vehicle_keys(t, file, v);
  auto& spec = v.setup.spec;
  auto& s = v.setup.initial;
  if (!seen.id) fail_at(file, t, "vehicle needs an 'id'");
  if (!seen.kind)
    fail_at(file, t, fmt::format("vehicle '{}' needs a 'kind' (\"mev\" or \"hdv\")", spec.id));
  if (seen.mode != nullptr && spec.kind == VehicleKind::kHdv)
    fail_at(file, *seen.mode,
            fmt::format("vehicle '{}': 'mode' is for MEVs (an HDV never cooperates)", spec.id));
  if (seen.track) {
    if (!seen.state_keys.empty())
      fail_at(file, t,
              fmt::format("vehicle '{}': '{}' comes from its track (its first sample)", spec.id,
                          seen.state_keys.front()));
    v.setup.track = seen.track->is_table()
                        ? parse_track_table(*seen.track->as_table(), file, spec.id)
                        : read_track_csv(*seen.track, file, spec.id);
    s = state_on_track(*v.setup.track, 0.0);
    v.y = s.y;
    return v;
  }
  if (!seen.x) fail_at(file, t, fmt::format("vehicle '{}' needs an 'x'", spec.id));
  if (!seen.speed) fail_at(file, t, fmt::format("vehicle '{}' needs a 'speed'", spec.id));
  if (v.lane.has_value() == v.y.has_value()) {
    fail_at(file, t, fmt::format("vehicle '{}' needs exactly one of 'lane' or 'y'", spec.id));
  }
  return v;
}

Road parse_road(const toml::table& t, const std::string& file) {
  Road road;
  visit_keys(t, file, "[road]",
             {{"lanes", integer_key(road.lanes, file, "lanes", lim::kLanes)},
              {"lane_width_m",
               number_key(road.lane_width_m, file, "lane_width_m", lim::kLaneWidthM, " m")}});
  return road;
}

Prediction parse_prediction(const toml::table& t, const std::string& file) {
  Prediction p;
  visit_keys(t, file, "[prediction]",
             {{"points", integer_key(p.points, file, "points", lim::kPredictionPoints)},
              {"dt_s", number_key(p.dt_s, file, "dt_s", lim::kStepS, " s")},
              {"decimation", integer_key(p.decimation, file, "decimation", lim::kDecimation)}});
  return p;
}

V2v parse_v2v(const toml::table& t, const std::string& file) {
  V2v v;
  visit_keys(
      t, file, "[v2v]",
      {{"latency_steps", integer_key(v.latency_steps, file, "latency_steps", lim::kLatencySteps)},
       {"loss", number_key(v.loss, file, "loss", lim::kLoss, "")},
       {"timeout_steps", integer_key(v.timeout_steps, file, "timeout_steps", lim::kTimeoutSteps)}});
  // A message is at least latency_steps old when it arrives, so a shorter timeout would
  // never use one.
  if (v.timeout_steps < v.latency_steps) {
    fail_at(file, t,
            fmt::format(
                "[v2v] timeout_steps {} is below latency_steps {}: no message would ever be used",
                v.timeout_steps, v.latency_steps));
  }
  return v;
}

View parse_view(const toml::table& t, const std::string& file) {
  View v;
  int seen = 0;
  auto corner = [&](double& out, const char* key) {
    return [&out, &seen, &file, key](const toml::node& m) {
      out = require_in(m, file, key, lim::kViewM, " m");
      ++seen;
    };
  };
  visit_keys(t, file, "[view]",
             {{"x_min_m", corner(v.x_min_m, "x_min_m")},
              {"x_max_m", corner(v.x_max_m, "x_max_m")},
              {"y_min_m", corner(v.y_min_m, "y_min_m")},
              {"y_max_m", corner(v.y_max_m, "y_max_m")}});
  if (seen != 4) fail_at(file, t, "[view] needs x_min_m, x_max_m, y_min_m and y_max_m");
  if (!(v.x_max_m > v.x_min_m) || !(v.y_max_m > v.y_min_m))
    fail_at(file, t, "[view] must have x_max_m > x_min_m and y_max_m > y_min_m");
  return v;
}

// [[expect]] N (kind): how messages name a criterion of the file.
std::string criterion_name(std::size_t index, const std::string& kind) {
  return kind.empty() ? fmt::format("[[expect]] {}", index + 1)
                      : fmt::format("[[expect]] {} ({})", index + 1, kind);
}

struct CriterionInput {
  Criterion criterion;
  const toml::node* node = nullptr;
};

CriterionValue criterion_value(const FieldSpec& f, const toml::node& n, const std::string& file) {
  switch (f.type) {
    case FieldType::kFlag:
      if (auto b = n.value_exact<bool>()) return *b;
      fail_at(file, n, fmt::format("'{}' must be true or false", f.key));
    case FieldType::kNumber:
      return require_number(n, file, f.key);
    case FieldType::kInteger: {
      const auto i = require_integer(n, file, f.key);
      if (i < 0 || i > 1000000000)
        fail_at(file, n, fmt::format("'{}' must be an integer in 0..1e9, got {}", f.key, i));
      return static_cast<double>(i);
    }
    case FieldType::kWord:
    case FieldType::kId:
      return require_string(n, file, f.key);
    case FieldType::kIds: {
      const auto* arr = n.as_array();
      if (!arr)
        fail_at(file, n,
                fmt::format("'{}' must be a list of vehicle ids, e.g. [\"M1\", \"M2\"]", f.key));
      std::vector<std::string> ids;
      for (const auto& e : *arr) ids.push_back(require_string(e, file, f.key));
      return ids;
    }
  }
  fail_at(file, n, fmt::format("'{}': unsupported field type", f.key));
}

// One [[expect]] table: its kind first, since the kind decides which keys it may have.
// Whether the criterion fits the scenario is checked once the vehicles are placed.
CriterionInput parse_criterion(const toml::table& t, const std::string& file, std::size_t index) {
  CriterionInput in{{}, &t};
  auto& c = in.criterion;
  const toml::node* kind_node = t.get("kind");
  if (!kind_node) fail_at(file, t, fmt::format("{} needs a 'kind'", criterion_name(index, "")));
  c.kind = require_string(*kind_node, file, "kind");
  const KindSpec* kind = criterion_kind(c.kind);
  if (!kind)
    fail_at(file, *kind_node,
            fmt::format("{}: {}", criterion_name(index, ""), criterion_problem(c, {})));
  for (const auto& [key, node] : t) {
    if (key.str() == "kind") continue;
    if (key.str() == "paper") {
      c.paper = require_string(node, file, "paper");
      continue;
    }
    if (key.str() == "open") {
      c.open = require_string(node, file, "open");
      continue;
    }
    const FieldSpec* f = criterion_field(*kind, key.str());
    if (!f) {
      fail_at(file, node,
              fmt::format("unknown key '{}' in {} (its keys: {})", key.str(),
                          criterion_name(index, c.kind), criterion_keys(*kind)));
    }
    c.fields[std::string(key.str())] = criterion_value(*f, node, file);
  }
  return in;
}

// Places the vehicles on the road (lane or y), then refuses duplicates, vehicles off the
// road and overlaps at t = 0.
std::vector<VehicleSetup> place_vehicles(std::vector<VehicleInput>& inputs, const Road& road,
                                         const std::string& file) {
  std::vector<VehicleSetup> out;
  std::set<std::string> ids;
  std::vector<const VehicleInput*> placed;
  for (auto& in : inputs) {
    auto& v = in.setup;
    if (!ids.insert(v.spec.id).second)
      fail_at(file, *in.node, fmt::format("duplicate vehicle id '{}'", v.spec.id));
    if (in.omit) continue;
    if (in.lane) {
      if (*in.lane < 0 || *in.lane >= road.lanes) {
        fail_at(file, *in.node,
                fmt::format("vehicle '{}': lane {} is not on a {}-lane road (lanes are 0..{})",
                            v.spec.id, *in.lane, road.lanes, road.lanes - 1));
      }
      v.initial.y = road.lane_centre_m(*in.lane);
    } else {
      v.initial.y = *in.y;
    }
    // A recorded car may straddle an edge line at t = 0 (its track is the truth): only its
    // centre needs to be on the road.
    const double half_w = v.track ? 0.0 : v.spec.width_m / 2;
    if (v.initial.y - half_w < road.y_min_m() - 1e-9 ||
        v.initial.y + half_w > road.y_max_m() + 1e-9) {
      fail_at(file, *in.node,
              fmt::format(
                  "vehicle '{}' is off the road: y = {} with width {} on a road from y = {} to {}",
                  v.spec.id, v.initial.y, v.spec.width_m, road.y_min_m(), road.y_max_m()));
    }
    out.push_back(v);
    placed.push_back(&in);
  }
  // A sweep along x: only vehicles whose x ranges meet can overlap (O(n log n) for the
  // 1024 vehicles a file may hold, instead of every pair).
  const auto reach = [&](std::size_t i) {
    return std::hypot(out[i].spec.length_m, out[i].spec.width_m) / 2;
  };
  std::vector<std::pair<double, std::size_t>> order;  // (rearmost x any corner can have, index)
  for (std::size_t i = 0; i < out.size(); ++i) order.emplace_back(out[i].initial.x - reach(i), i);
  std::sort(order.begin(), order.end());
  for (std::size_t p = 0; p < order.size(); ++p) {
    const std::size_t i = order[p].second;
    for (std::size_t q = p + 1; q < order.size(); ++q) {
      const std::size_t j = order[q].second;
      if (order[q].first > out[i].initial.x + reach(i)) break;
      if (boxes_overlap(vehicle_box(out[i].spec, out[i].initial),
                        vehicle_box(out[j].spec, out[j].initial))) {
        const auto [first, second] = std::minmax(i, j);
        fail_at(file, *placed[second]->node,
                fmt::format("vehicles '{}' and '{}' overlap at t = 0", out[first].spec.id,
                            out[second].spec.id));
      }
    }
  }
  return out;
}

// The work budget (limits.hpp): refused before anything runs.
void check_work(const Scenario& sc, const std::string& file, double max_work) {
  // The budget itself is an input: NaN would let every run through, as would infinity.
  if (!(max_work >= limits::kMaxWork.min && max_work <= limits::kMaxWork.max)) {
    throw InputError("max_work", fmt::format("expected a finite number in {:g}..{:g}, got {}",
                                             limits::kMaxWork.min, limits::kMaxWork.max, max_work));
  }
  std::size_t mevs = 0;
  for (const auto& v : sc.vehicles) mevs += v.spec.kind == VehicleKind::kMev ? 1 : 0;
  const double work = static_cast<double>(sc.steps()) *
                      static_cast<double>(std::max<std::size_t>(mevs, 1)) *
                      static_cast<double>(sc.vehicles.size()) * sc.prediction.points;
  if (work > max_work) {
    throw InputError(
        file,
        fmt::format("the run needs {:.3g} units of work ({} steps x {} MEVs x {} vehicles x {} "
                    "prediction points), above the limit of {:.3g}; raise it with --max-work",
                    work, sc.steps(), mevs, sc.vehicles.size(), sc.prediction.points, max_work));
  }
  // The run's work is counted after each step (simulate), so one step's planning may not
  // take more than the budget, or the default budget when that is larger (a run stops
  // within one step of passing its budget): each MEV optimises two trajectories, each by
  // Twiddle runs of up to max_evaluations (two, and one more for each extension that is
  // on), plus a few single evaluations (the extensions' starts, the safe default's).
  const int runs =
      2 + (sc.planner.brake_start_decel > 0.0 ? 1 : 0) + (sc.planner.manoeuvre_starts ? 1 : 0);
  const double evaluations = 2.0 * (runs * static_cast<double>(sc.planner.max_evaluations) + 16.0);
  const double step = static_cast<double>(mevs) * evaluations *
                      static_cast<double>(sc.vehicles.size() + 1) * sc.prediction.points /
                      limits::kEvaluationsPerWorkUnit;
  if (step > std::max(max_work, limits::kDefaultMaxWork)) {
    throw InputError(
        file, fmt::format(
                  "one planning update could take {:.3g} units of work ({} MEVs x {:.3g} cost "
                  "evaluations x ({} vehicles + 1) x {} prediction points / {:g}), above the limit "
                  "of {:.3g}; lower [planner] max_evaluations or raise --max-work",
                  step, mevs, evaluations, sc.vehicles.size(), sc.prediction.points,
                  limits::kEvaluationsPerWorkUnit, std::max(max_work, limits::kDefaultMaxWork)));
  }
}

// The file's profile, or the default for a file that names none.
Profile read_profile(const toml::table& root, const std::string& file) {
  const toml::node* n = root.get("profile");
  if (!n) return kDefaultProfile;
  const std::string name = require_string(*n, file, "profile");
  const auto profile = profile_named(name);
  if (!profile)
    fail_at(file, *n, fmt::format("'profile' must be \"paper\" or \"safe\", got \"{}\"", name));
  return *profile;
}

// What the scenario's top level gave, beyond the values it set.
struct ScenarioKeys {
  bool name = false, duration = false, road = false, vehicles = false;
  std::vector<VehicleInput> inputs;
  std::vector<CriterionInput> criteria;
};

// Reads each top-level key into `sc`, refusing unknown keys and bad values.
ScenarioKeys read_scenario_keys(const toml::table& root, const std::string& file, Scenario& sc) {
  ScenarioKeys seen;
  visit_keys(
      root, file, "the scenario",
      {
          {"name",
           [&](const toml::node& n) {
             sc.name = require_string(n, file, "name");
             seen.name = true;
           }},
          {"title", [&](const toml::node& n) { sc.title = require_string(n, file, "title"); }},
          {"profile", [](const toml::node&) {}},  // read above
          {"figure", [&](const toml::node& n) { sc.figure = require_string(n, file, "figure"); }},
          {"duration_s",
           [&](const toml::node& n) {
             sc.duration_s = require_in(n, file, "duration_s", lim::kDurationS, " s");
             seen.duration = true;
           }},
          {"dt_s", number_key(sc.dt_s, file, "dt_s", lim::kStepS, " s")},
          {"seed",
           [&](const toml::node& n) {
             const auto s = require_integer(n, file, "seed");
             if (s < 0) fail_at(file, n, "'seed' must be >= 0");
             sc.seed = static_cast<std::uint64_t>(s);
           }},
          {"road",
           [&](const toml::node& n) {
             seen.road = true;
             sc.road = parse_road(require_table(n, file, "road"), file);
           }},
          {"prediction",
           [&](const toml::node& n) {
             sc.prediction = parse_prediction(require_table(n, file, "prediction"), file);
           }},
          {"weights",
           [&](const toml::node& n) {
             sc.weights = apply_weights_table(require_table(n, file, "weights"), file, sc.weights);
           }},
          {"planner",
           [&](const toml::node& n) {
             sc.planner = apply_planner_table(require_table(n, file, "planner"), file, sc.planner);
           }},
          {"view",
           [&](const toml::node& n) {
             sc.view = parse_view(require_table(n, file, "view"), file);
           }},
          {"v2v",
           [&](const toml::node& n) { sc.v2v = parse_v2v(require_table(n, file, "v2v"), file); }},
          {"vehicles",
           [&](const toml::node& n) {
             const auto* arr = n.as_array();
             if (!arr) fail_at(file, n, "'vehicles' must be an array of tables ([[vehicles]])");
             if (static_cast<double>(arr->size()) > lim::kVehicles.max)
               fail_at(file, n,
                       fmt::format("at most {} vehicles, got {}", lim::kVehicles.max, arr->size()));
             for (const auto& e : *arr)
               seen.inputs.push_back(parse_vehicle(require_table(e, file, "vehicles"), file));
             seen.vehicles = true;
           }},
          {"expect",
           [&](const toml::node& n) {
             const auto* arr = n.as_array();
             if (!arr) fail_at(file, n, "'expect' must be an array of tables ([[expect]])");
             for (const auto& e : *arr)
               seen.criteria.push_back(
                   parse_criterion(require_table(e, file, "expect"), file, seen.criteria.size()));
           }},
      });
  return seen;
}

// The vehicles placed on the road and the criteria checked against them.
void add_vehicles_and_criteria(ScenarioKeys& seen, const std::string& file, Scenario& sc) {
  if (!seen.vehicles || seen.inputs.empty())
    throw InputError(file, "no vehicles: add at least one [[vehicles]] table");
  sc.vehicles = place_vehicles(seen.inputs, sc.road, file);
  if (sc.vehicles.empty())
    throw InputError(file, "no vehicles: every [[vehicles]] table has omit = true");
  double samples = 0;
  for (const auto& v : sc.vehicles)
    samples += v.track ? static_cast<double>(v.track->samples.size()) : 0.0;
  if (samples > lim::kTrackSamplesPerScenario)
    throw InputError(
        file, fmt::format("the tracks hold {} samples, more than the limit of {:g} in one scenario",
                          samples, lim::kTrackSamplesPerScenario));
  for (std::size_t i = 0; i < seen.criteria.size(); ++i) {
    const auto& c = seen.criteria[i].criterion;
    if (auto problem = criterion_problem(c, sc); !problem.empty())
      fail_at(file, *seen.criteria[i].node,
              fmt::format("{}: {}", criterion_name(i, c.kind), problem));
    sc.expect.push_back(c);
  }
}

Scenario parse_scenario(const toml::table& root, const std::string& file, const Parameters& base,
                        double max_work) {
  Scenario sc;
  sc.weights = base.weights;
  sc.planner = base.planner;
  // The profile first, whatever the key order: the file's own [weights] and [planner]
  // tables go over it.
  sc.profile = read_profile(root, file);
  apply_profile(sc.profile, sc.weights, sc.planner);
  ScenarioKeys seen = read_scenario_keys(root, file, sc);
  if (!seen.name) throw InputError(file, "missing 'name'");
  if (sc.name.empty()) throw InputError(file, "'name' must not be empty");
  if (!seen.duration) throw InputError(file, "missing 'duration_s'");
  if (!seen.road) throw InputError(file, "missing [road] table");
  add_vehicles_and_criteria(seen, file, sc);
  if (sc.steps() < 1)
    throw InputError(file, fmt::format("duration_s {} is shorter than one step of {} s",
                                       sc.duration_s, sc.dt_s));
  check_work(sc, file, max_work);
  sc.max_work.units = max_work;
  return sc;
}

}  // namespace

int Scenario::steps() const { return static_cast<int>(std::lround(duration_s / dt_s)); }

Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options) {
  return parse_scenario_text(read_whole_file(file, "scenario file", kMaxTomlFileBytes),
                             file.string(), options);
}

Scenario parse_scenario_text(const std::string& toml_text, const std::string& where,
                             const LoadOptions& options) {
  toml::table root = parse_toml(toml_text, where);
  apply_overrides(root, options.overrides);
  Scenario sc = parse_scenario(root, where, options.base, options.max_work);
  sc.overrides = options.overrides;
  // Whatever the work budget: a record larger than dvp reads is never written.
  if (const std::uint64_t bytes = record_bytes_bound(sc); bytes > kMaxInputFileBytes) {
    throw InputError(
        where,
        fmt::format("its run record could take {:.3g} bytes ({} steps x {} vehicles, {} prediction "
                    "points), more than the {} dvp reads back; shorten duration_s, or raise dt_s",
                    static_cast<double>(bytes), sc.steps() + 1, sc.vehicles.size(),
                    sc.prediction.points, kMaxInputFileBytes));
  }
  return sc;
}

}  // namespace dvp::record
