// Criteria on vehicles against each other: collisions, getting past obstacles (II.A:
// M1 swerves round its obstacle; IV.C.2: the MEVs pass through the gap in turn), and
// MEVs left standing where they could move on (stranded, criteria.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "criteria_kinds.hpp"

namespace dvp::record {
namespace {

double front(const VehicleRecord& v) { return v.state.x + v.spec.length_m / 2; }
double rear(const VehicleRecord& v) { return v.state.x - v.spec.length_m / 2; }

// Whether MEV `i` at one step is slow with somewhere to go (criteria.hpp, (a) or (b)).
bool could_move_on(const StepRecord& step, std::size_t i, const Road& road) {
  const auto& me = step.vehicles[i];
  if (!(me.state.speed < kStrandedSpeedMps)) return false;
  const int lane = road.lane_at(me.state.y);
  double gap_ahead =
      std::numeric_limits<double>::infinity();  // own front to the next rear in its lane
  bool free_below = lane > 0, free_above = lane + 1 < road.lanes;
  for (std::size_t j = 0; j < step.vehicles.size(); ++j) {
    if (j == i) continue;
    const auto& o = step.vehicles[j];
    const int their_lane = road.lane_at(o.state.y);
    const double dx = o.state.x - me.state.x;
    if (their_lane == lane && dx > 0) gap_ahead = std::min(gap_ahead, rear(o) - front(me));
    const bool in_window = dx >= -kFreeBehindM && dx <= kFreeAheadM;
    if (in_window && their_lane == lane - 1) free_below = false;
    if (in_window && their_lane == lane + 1) free_above = false;
  }
  const bool clear_lane = gap_ahead >= kClearAheadM;
  const bool can_turn_out = (free_below || free_above) && gap_ahead >= kTurnOutRoomM;
  return clear_lane || can_turn_out;
}

}  // namespace

std::vector<std::string> stranded_mevs(const RunRecord& run) {
  std::vector<std::string> out;
  const double needed = kStrandedForS - 1e-9;
  for (const std::size_t i : criteria::mev_indices(run)) {
    int streak = 0, longest = 0;
    for (const auto& step : run.steps) {
      streak = could_move_on(step, i, run.scenario.road) ? streak + 1 : 0;
      longest = std::max(longest, streak);
    }
    if (longest * run.scenario.dt_s >= needed) out.push_back(run.scenario.vehicles[i].spec.id);
  }
  return out;
}

namespace criteria {

CriterionResult no_collision(const Criterion& c, const RunRecord& run) {
  const auto ids = c.ids("vehicles");
  const auto involved = [&](const std::string& id) {
    return ids.empty() || std::find(ids.begin(), ids.end(), id) != ids.end();
  };
  CriterionResult r;
  r.description =
      ids.empty() ? "no collision (count)" : fmt::format("no collision of {} (count)", joined(ids));
  int n = 0;
  for (const auto& col : run.collisions) {
    if (!involved(col.a) && !involved(col.b)) continue;
    if (n++ == 0) r.detail = fmt::format("first: {} and {} at step {}", col.a, col.b, col.step);
  }
  r.measured = n;
  r.pass = n == 0;
  return r;
}

// A vehicle is beyond the obstacles at a step when its rear is at least margin_m past
// the frontmost obstacle's front; it passes them when it is beyond them at the end, and
// its place in the order is the first step it is beyond them.
CriterionResult passes(const Criterion& c, const RunRecord& run) {
  const auto ids = c.ids("vehicles"), obstacles = c.ids("obstacles");
  const bool in_order = c.flag("in_order", false);
  const double margin = c.number("margin_m", 0.0);
  std::vector<std::size_t> obstacle_index;
  for (const auto& o : obstacles) obstacle_index.push_back(index_of(run, o));
  const auto beyond = [&](std::size_t k, std::size_t v) {
    double f = -std::numeric_limits<double>::infinity();
    for (const std::size_t o : obstacle_index) f = std::max(f, front(at(run, k, o)));
    return rear(at(run, k, v)) - f >= margin;
  };
  const std::size_t end = run.steps.size() - 1;
  CriterionResult r;
  int passed = 0;
  bool ordered = true;
  std::size_t previous = 0;
  bool any_before = false;
  for (const auto& id : ids) {
    const std::size_t v = index_of(run, id);
    std::size_t first = run.steps.size();
    for (std::size_t k = 0; k <= end && first == run.steps.size(); ++k) {
      if (beyond(k, v)) first = k;
    }
    const bool ok = beyond(end, v);
    r.detail +=
        fmt::format("{}{} {}", r.detail.empty() ? "" : ", ", id,
                    ok ? fmt::format("beyond from step {}", first) : "not beyond at the end");
    if (!ok) continue;
    ++passed;
    if (any_before && first <= previous) ordered = false;
    previous = first;
    any_before = true;
  }
  const std::string who =
      in_order && ids.size() > 1 ? fmt::format("{} in that order", joined(ids)) : joined(ids);
  std::string what =
      fmt::format("{} {} {}{}", who, ids.size() > 1 ? "pass" : "passes", joined(obstacles),
                  margin != 0.0 ? fmt::format(" by {} m", margin) : "");
  r.measured = passed;
  const bool explicit_bounds = c.has("min") || c.has("max");
  r.description = explicit_bounds ? what + " (count)" + bounds_text(c)
                                  : fmt::format("{} (count of {})", what, ids.size());
  r.pass = (explicit_bounds ? within_bounds(c, passed) : passed == static_cast<int>(ids.size())) &&
           (!in_order || ordered);
  if (in_order && !ordered) r.detail += "; out of order";
  return r;
}

CriterionResult stranded(const Criterion& c, const RunRecord& run) {
  const auto ids = c.ids("vehicles");
  const int most = static_cast<int>(c.number("max", 0));
  std::vector<std::string> found;
  for (const auto& id : stranded_mevs(run)) {
    if (ids.empty() || std::find(ids.begin(), ids.end(), id) != ids.end()) found.push_back(id);
  }
  CriterionResult r;
  r.description =
      fmt::format("stranded MEVs{} (count) <= {}", ids.empty() ? "" : " of " + joined(ids), most);
  r.measured = static_cast<double>(found.size());
  r.pass = static_cast<int>(found.size()) <= most;
  r.detail = joined(found);
  return r;
}

}  // namespace criteria
}  // namespace dvp::record
