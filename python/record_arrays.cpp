#include "record_arrays.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "dvp/record/record.hpp"
#include "numpy_check.hpp"

namespace py = pybind11;

namespace dvp::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The columns of Record.states, in VehicleState's order.
constexpr std::array<const char*, 6> kStateFields{"x",     "y",     "heading",
                                                  "speed", "accel", "yaw_rate"};

py::object read_only(py::array a) {
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// (steps, vehicles) of one number per vehicle per step; `value` gives NaN where the record
// holds none.
template <class F>
py::object per_vehicle(const record::RunRecord& r, F value) {
  const auto s = static_cast<py::ssize_t>(r.steps.size()),
             v = static_cast<py::ssize_t>(r.scenario.vehicles.size());
  py::array_t<double> a({s, v});
  auto out = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < s; ++i)
    for (py::ssize_t j = 0; j < v; ++j) out(i, j) = value(r.steps[i].vehicles[j]);
  return read_only(a);
}

// (steps, vehicles, prediction points, 2): x, y of each point; NaN where `points` gives none.
template <class F>
py::object per_point(const record::RunRecord& r, F points) {
  const auto s = static_cast<py::ssize_t>(r.steps.size()),
             v = static_cast<py::ssize_t>(r.scenario.vehicles.size());
  const auto p = static_cast<py::ssize_t>(r.scenario.prediction.points);
  py::array_t<double> a({s, v, p, py::ssize_t{2}});
  auto out = a.mutable_unchecked<4>();
  for (py::ssize_t i = 0; i < s; ++i) {
    for (py::ssize_t j = 0; j < v; ++j) {
      const std::vector<record::Point>* pts = points(r.steps[i].vehicles[j]);
      for (py::ssize_t k = 0; k < p; ++k) {
        const bool have = pts != nullptr && k < static_cast<py::ssize_t>(pts->size());
        out(i, j, k, 0) = have ? (*pts)[k].x : kNaN;
        out(i, j, k, 1) = have ? (*pts)[k].y : kNaN;
      }
    }
  }
  return read_only(a);
}

const std::vector<record::Point>* points_of(const std::optional<record::TrajectoryRecord>& t) {
  return t ? &t->points : nullptr;
}

}  // namespace

py::object Record::array(const std::string& name) {
  py::str key(name);
  if (cache_.contains(key)) return cache_[key];
  require_numpy(("dvpsim.Record." + name).c_str());
  py::object a = build(name);
  cache_[key] = a;
  return a;
}

py::object Record::build(const std::string& name) {
  const record::RunRecord& r = *run_;
  const auto s = static_cast<py::ssize_t>(r.steps.size()),
             v = static_cast<py::ssize_t>(r.scenario.vehicles.size());
  if (name == "step" || name == "t") {
    if (name == "step") {
      py::array_t<std::int64_t> a(s);
      for (py::ssize_t i = 0; i < s; ++i) a.mutable_at(i) = r.steps[i].step;
      return read_only(a);
    }
    py::array_t<double> a(s);
    for (py::ssize_t i = 0; i < s; ++i) a.mutable_at(i) = r.steps[i].t_s;
    return read_only(a);
  }
  if (name == "states") {
    py::array_t<double> a({s, v, static_cast<py::ssize_t>(kStateFields.size())});
    auto out = a.mutable_unchecked<3>();
    for (py::ssize_t i = 0; i < s; ++i) {
      for (py::ssize_t j = 0; j < v; ++j) {
        const auto& st = r.steps[i].vehicles[j].state;
        const std::array<double, 6> values{st.x, st.y, st.heading, st.speed, st.accel, st.yaw_rate};
        for (std::size_t f = 0; f < values.size(); ++f)
          out(i, j, static_cast<py::ssize_t>(f)) = values[f];
      }
    }
    return read_only(a);
  }
  for (std::size_t f = 0; f < kStateFields.size(); ++f) {
    // A view into `states`, not a copy.
    if (name == kStateFields[f]) return array("states")[py::make_tuple(py::ellipsis(), f)];
  }
  if (name == "collided") {
    py::array_t<bool> a({s, v});
    auto out = a.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < s; ++i)
      for (py::ssize_t j = 0; j < v; ++j) out(i, j) = r.steps[i].vehicles[j].collided;
    return read_only(a);
  }
  if (name == "importance") {
    return per_vehicle(r, [](const record::VehicleRecord& x) {
      return x.spec.kind == record::VehicleKind::kMev ? x.importance : kNaN;
    });
  }
  if (name == "planned_cost") {
    return per_vehicle(
        r, [](const record::VehicleRecord& x) { return x.planned ? x.planned->cost : kNaN; });
  }
  if (name == "desired_cost") {
    return per_vehicle(
        r, [](const record::VehicleRecord& x) { return x.desired ? x.desired->cost : kNaN; });
  }
  if (name == "planned")
    return per_point(r, [](const record::VehicleRecord& x) { return points_of(x.planned); });
  if (name == "desired")
    return per_point(r, [](const record::VehicleRecord& x) { return points_of(x.desired); });
  if (name == "forecast") {
    return per_point(
        r, [](const record::VehicleRecord& x) { return x.forecast ? &*x.forecast : nullptr; });
  }
  throw std::logic_error("no record array named " + name);
}

namespace {

// Each array's docstring: shape, dtype and unit.
constexpr std::array<std::pair<const char*, const char*>, 16> kArrays{{
    {"step", "(S,) int64: the step numbers"},
    {"t", "(S,) float64: each step's time in seconds"},
    {"states",
     "(S, V, 6) float64: x, y [m], heading [rad], speed [m/s], accel [m/s^2], "
     "yaw_rate [rad/s] (state_fields)"},
    {"x", "(S, V) float64: x along the road [m] (a view into states)"},
    {"y", "(S, V) float64: y across the road [m] (a view into states)"},
    {"heading", "(S, V) float64: heading [rad] (a view into states)"},
    {"speed", "(S, V) float64: speed [m/s] (a view into states)"},
    {"accel", "(S, V) float64: longitudinal acceleration [m/s^2] (a view into states)"},
    {"yaw_rate", "(S, V) float64: yaw rate [rad/s] (a view into states)"},
    {"collided", "(S, V) bool: whether the vehicle is in a collision at the step"},
    {"importance", "(S, V) float64: importance K of each MEV (NaN for HDVs)"},
    {"planned_cost", "(S, V) float64: cost of each MEV's planned trajectory (NaN for HDVs)"},
    {"desired_cost", "(S, V) float64: cost of each MEV's desired trajectory (NaN for HDVs)"},
    {"planned", "(S, V, P, 2) float64: each MEV's broadcast planned points (x, y) [m]"},
    {"desired", "(S, V, P, 2) float64: each MEV's desired points (x, y) [m]"},
    {"forecast", "(S, V, P, 2) float64: where the MEVs' planners predicted each HDV [m]"},
}};

// One entry per vehicle in scenario order, f(vehicle) each.
template <typename F>
py::list per_vehicle(const Record& r, F&& f) {
  py::list l;
  for (const auto& v : r.run().scenario.vehicles) l.append(f(v));
  return l;
}

void bind_arrays(py::class_<Record>& c) {
  for (const auto& [name, doc] : kArrays) {
    c.def_property_readonly(
        name, [n = std::string(name)](Record& r) { return r.array(n); }, doc);
  }
  // A constant, so a class attribute (a static property's docstring would be lost: a
  // property subclass without a __dict__ drops it); the class docstring says what it is.
  py::tuple fields(kStateFields.size());
  for (std::size_t i = 0; i < kStateFields.size(); ++i) fields[i] = kStateFields[i];
  c.attr("state_fields") = fields;
}

void bind_vehicles(py::class_<Record>& c) {
  c.def_property_readonly(
      "scenario", [](const Record& r) { return r.run().scenario; },
      "The scenario the run was made from, as a dvpsim.Scenario");
  c.def_property_readonly(
      "name", [](const Record& r) { return r.run().scenario.name; }, "The scenario's name");
  c.def_property_readonly(
      "ids",
      [](const Record& r) {
        return per_vehicle(r, [](const record::VehicleSetup& v) { return py::str(v.spec.id); });
      },
      "The vehicles' ids in scenario order: the V columns of the arrays");
  c.def_property_readonly(
      "kinds",
      [](const Record& r) {
        return per_vehicle(r, [](const record::VehicleSetup& v) {
          return py::str(record::to_string(v.spec.kind));
        });
      },
      "Each vehicle's kind, 'mev' or 'hdv'");
  c.def_property_readonly(
      "modes",
      [](const Record& r) {
        return per_vehicle(r, [](const record::VehicleSetup& v) -> py::object {
          if (v.spec.kind != record::VehicleKind::kMev) return py::none();
          return py::str(record::to_string(v.spec.mode));
        });
      },
      "Each vehicle's mode (None for HDVs)");
  c.def_property_readonly(
      "mevs",
      [](const Record& r) {
        py::list l;
        const auto& vs = r.run().scenario.vehicles;
        for (std::size_t j = 0; j < vs.size(); ++j)
          if (vs[j].spec.kind == record::VehicleKind::kMev) l.append(j);
        return l;
      },
      "Column indices (into the (S, V) arrays) of the MEVs");
}

void bind_outcome(py::class_<Record>& c) {
  c.def_property_readonly(
      "collisions",
      [](const Record& r) {
        py::list l;
        for (const auto& x : r.run().collisions) {
          l.append(py::dict(py::arg("step") = x.step, py::arg("a") = x.a, py::arg("b") = x.b,
                            py::arg("cost") = x.cost));
        }
        return l;
      },
      "The run's collisions as dicts: step, a and b (vehicle ids) and cost");
  c.def_property_readonly(
      "outcome",
      [](const Record& r) {
        const auto& o = r.run().outcome;
        return py::dict(py::arg("collision_cost") = o.collision_cost,
                        py::arg("halting_cost") = o.halting_cost, py::arg("score") = o.score);
      },
      "The run's collision cost, halting cost and score, as run.json records them");
  c.def(
      "__len__", [](const Record& r) { return r.run().steps.size(); }, "The number of steps");
  c.def(
      "to_json",
      [](const Record& r, const std::string& path) {
        py::gil_scoped_release release;
        record::write_run(r.run(), path);
      },
      py::arg("path"), "Write run.json (the same bytes as `dvp run`), atomically");
  c.def("__repr__", [](const Record& r) {
    return "<dvpsim.Record '" + r.run().scenario.name +
           "': " + std::to_string(r.run().steps.size()) + " steps, " +
           std::to_string(r.run().scenario.vehicles.size()) + " vehicles>";
  });
}

}  // namespace

void bind_record(py::module_& m) {
  auto c = py::class_<Record>(m, "Record", R"(A run: dvpsim.run() or dvpsim.load_run().

Per-step arrays (read-only numpy, built once on first access; S steps, V vehicles in
scenario order, P prediction points). NaN where the record holds nothing (an HDV's
importance, costs and trajectories; an MEV's forecast):
  step (S,) int64, t (S,) seconds
  states (S, V, 6): x, y, heading, speed, accel, yaw_rate (state_fields)
  x, y, heading, speed, accel, yaw_rate (S, V): views into states
  collided (S, V) bool, importance (S, V), planned_cost, desired_cost (S, V)
  planned, desired (S, V, P, 2): broadcast points (x, y), point k at t + (k + 1) * prediction dt
  forecast (S, V, P, 2): where the MEVs' planners predicted each HDV)");
  bind_arrays(c);
  bind_vehicles(c);
  bind_outcome(c);
}

}  // namespace dvp::python
