// Criteria on each vehicle's own motion over the run: braking, speed kept, steering,
// lanes (II.A Fig. 3's hard braking, IV.C.1 Fig. 4's outcome, IV.C.2's gap taken first).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "criteria_kinds.hpp"

namespace dvp::record::criteria {
namespace {

double min_accel(const RunRecord& run, std::size_t v) {
  double m = INFINITY;
  for (std::size_t k = 0; k < run.steps.size(); ++k) m = std::min(m, at(run, k, v).state.accel);
  return m;
}

double min_speed(const RunRecord& run, std::size_t v) {
  double m = INFINITY;
  for (std::size_t k = 0; k < run.steps.size(); ++k) m = std::min(m, at(run, k, v).state.speed);
  return m;
}

double max_lateral_offset(const RunRecord& run, std::size_t v) {
  double m = 0.0;
  const double y0 = at(run, 0, v).state.y;
  for (std::size_t k = 0; k < run.steps.size(); ++k)
    m = std::max(m, std::abs(at(run, k, v).state.y - y0));
  return m;
}

int lane_at_step(const RunRecord& run, std::size_t k, std::size_t v) {
  return run.scenario.road.lane_at(at(run, k, v).state.y);
}

const VehicleRecord& last(const RunRecord& run, std::size_t v) {
  return run.steps.back().vehicles[v];
}

}  // namespace

CriterionResult motion(const Criterion& c, const RunRecord& run) {
  const std::string id = c.word("vehicle"), measure = c.word("measure");
  const std::size_t v = index_of(run, id);
  if (measure == "min_accel")
    return bounded(c, fmt::format("{} minimum acceleration (m/s^2)", id), min_accel(run, v));
  if (measure == "min_speed")
    return bounded(c, fmt::format("{} minimum speed (m/s)", id), min_speed(run, v));
  if (measure == "final_speed")
    return bounded(c, fmt::format("{} final speed (m/s)", id), last(run, v).state.speed);
  return bounded(c, fmt::format("{} max |y - y0| (m)", id), max_lateral_offset(run, v));
}

CriterionResult brakes_below(const Criterion& c, const RunRecord& run) {
  const std::string id = c.word("vehicle");
  const double limit = c.number("speed_mps");
  const bool ever = c.flag("ever", true);
  const std::size_t v = index_of(run, id);
  CriterionResult r;
  r.description =
      ever ? fmt::format("{} speed falls below {} m/s at some step (minimum, m/s)", id, limit)
           : fmt::format("{} speed never falls below {} m/s (minimum, m/s)", id, limit);
  r.measured = min_speed(run, v);
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    if (at(run, k, v).state.speed < limit) {
      r.detail = fmt::format("first below at step {}", k);
      break;
    }
  }
  r.pass = ever == (r.measured < limit);
  return r;
}

CriterionResult lane_change(const Criterion& c, const RunRecord& run) {
  const auto ids = c.ids("vehicles");
  const bool changes = c.flag("changes", true);
  CriterionResult r;
  const bool one = ids.size() == 1;
  r.description = changes ? fmt::format("{} {} in another lane than {} first (count)", joined(ids),
                                        one ? "ends" : "end", one ? "its" : "their")
                          : fmt::format("{} {} in {} first lane (count changed)", joined(ids),
                                        one ? "ends" : "end", one ? "its" : "their");
  int changed = 0;
  for (const auto& id : ids) {
    const std::size_t v = index_of(run, id);
    const int from = lane_at_step(run, 0, v), to = lane_at_step(run, run.steps.size() - 1, v);
    changed += from != to;
    r.detail += fmt::format("{}{} lane {} -> {}", r.detail.empty() ? "" : ", ", id, from, to);
  }
  r.measured = changed;
  r.pass = changes ? changed == static_cast<int>(ids.size()) : changed == 0;
  return r;
}

// The first step whose centre is in the lane; a vehicle that never enters counts as
// entering after the run's end.
CriterionResult enters_lane(const Criterion& c, const RunRecord& run) {
  const std::string id = c.word("vehicle");
  const int lane = static_cast<int>(c.number("lane"));
  const auto before = c.ids("before");
  const auto first_in = [&](const std::string& who) {
    const std::size_t v = index_of(run, who);
    for (std::size_t k = 0; k < run.steps.size(); ++k) {
      if (lane_at_step(run, k, v) == lane) return k;
    }
    return run.steps.size();
  };
  CriterionResult r;
  r.description = before.empty()
                      ? fmt::format("{} enters lane {} (step)", id, lane)
                      : fmt::format("{} enters lane {} before {} (step)", id, lane, joined(before));
  const std::size_t mine = first_in(id);
  r.measured = static_cast<double>(mine);
  r.pass = mine < run.steps.size();
  for (const auto& b : before) {
    const std::size_t theirs = first_in(b);
    r.pass = r.pass && mine < theirs;
    r.detail += fmt::format("{}{} at {}", r.detail.empty() ? "" : ", ", b,
                            theirs < run.steps.size() ? fmt::format("step {}", theirs) : "no step");
  }
  if (mine == run.steps.size())
    r.detail = fmt::format("{} never does", id) + (r.detail.empty() ? "" : "; " + r.detail);
  return r;
}

CriterionResult count(const Criterion& c, const RunRecord& run) {
  std::vector<std::string> parts;
  if (c.has("speed_kept_at_least"))
    parts.push_back(fmt::format("final speed >= {} x initial", c.number("speed_kept_at_least")));
  if (c.has("changes_lane"))
    parts.push_back(c.flag("changes_lane", true) ? "in another lane at the end"
                                                 : "in their first lane at the end");
  if (c.has("accel_at_most"))
    parts.push_back(fmt::format("braking to <= {} m/s^2", c.number("accel_at_most")));
  if (c.has("steers_at_least_m"))
    parts.push_back(fmt::format("steering >= {} m", c.number("steers_at_least_m")));
  if (c.has("beyond_x_m"))
    parts.push_back(fmt::format("x > {} m at the end", c.number("beyond_x_m")));
  std::vector<std::string> counted;
  const std::size_t end = run.steps.size() - 1;
  for (const std::size_t v : mev_indices(run)) {
    const auto& a = at(run, 0, v).state;
    const auto& b = at(run, end, v).state;
    bool ok = true;
    if (c.has("speed_kept_at_least"))
      ok = ok && b.speed >= c.number("speed_kept_at_least") * a.speed;
    if (c.has("changes_lane"))
      ok = ok &&
           c.flag("changes_lane", true) == (lane_at_step(run, 0, v) != lane_at_step(run, end, v));
    if (c.has("accel_at_most")) ok = ok && min_accel(run, v) <= c.number("accel_at_most");
    if (c.has("steers_at_least_m"))
      ok = ok && max_lateral_offset(run, v) >= c.number("steers_at_least_m");
    if (c.has("beyond_x_m")) ok = ok && b.x > c.number("beyond_x_m");
    if (ok) counted.push_back(run.scenario.vehicles[v].spec.id);
  }
  std::string what = "MEVs";
  for (std::size_t i = 0; i < parts.size(); ++i) what += (i == 0 ? " " : ", ") + parts[i];
  return bounded(c, what + " (count)", static_cast<double>(counted.size()), joined(counted));
}

}  // namespace dvp::record::criteria
