// Outcome metrics from a RunRecord: footprint gaps, speeds kept, lane changes.
#include "dvp/reports/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "dvp/base/error.hpp"
#include "dvp/base/printable.hpp"
#include "dvp/record/geometry.hpp"

namespace dvp::reports {

double rectangle_gap_m(const record::VehicleRecord& a, const record::VehicleRecord& b) {
  return record::box_gap_m(record::vehicle_box(a.spec, a.state),
                           record::vehicle_box(b.spec, b.state));
}

// The pair a scan of every pair in scenario order finds (the least gap, a tie to the
// first pair i < j), without the gaps of pairs too far apart along the road to reach the
// best so far: a gap is at least the centres' distance along x less both half diagonals,
// and the margin is far above the rounding of box_gap_m's distances.
Separation min_separation_at(const record::StepRecord& step) {
  constexpr double kMarginM = 1e-6;
  const auto& v = step.vehicles;
  std::vector<std::size_t> order(v.size());
  std::vector<double> radius(v.size());
  double widest = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    order[i] = i;
    radius[i] = std::hypot(v[i].spec.length_m / 2, v[i].spec.width_m / 2);
    widest = std::max(widest, radius[i]);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return v[a].state.x < v[b].state.x; });
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_a = v.size(), best_b = v.size();
  for (std::size_t p = 0; p < order.size(); ++p) {
    const std::size_t i = order[p];
    for (std::size_t q = p + 1; q < order.size(); ++q) {
      const std::size_t j = order[q];
      const double dx = v[j].state.x - v[i].state.x;
      if (dx - radius[i] - widest > best + kMarginM) break;  // so is every later one
      if (v[i].spec.kind != record::VehicleKind::kMev &&
          v[j].spec.kind != record::VehicleKind::kMev)
        continue;
      if (dx - radius[i] - radius[j] > best + kMarginM) continue;
      const std::size_t a = std::min(i, j), b = std::max(i, j);
      const double gap = rectangle_gap_m(v[a], v[b]);
      if (gap < best || (gap == best && std::pair(a, b) < std::pair(best_a, best_b))) {
        best = gap;
        best_a = a;
        best_b = b;
      }
    }
  }
  Separation out;
  out.gap_m = best;
  if (best_a < v.size()) out = {best, step.step, v[best_a].spec.id, v[best_b].spec.id};
  return out;
}

Separation min_separation(const record::RunRecord& run) {
  Separation best;
  best.gap_m = std::numeric_limits<double>::infinity();
  for (const auto& step : run.steps) {
    Separation s = min_separation_at(step);
    if (s.gap_m < best.gap_m) best = std::move(s);
  }
  return best;
}

std::vector<double> min_separation_series(const record::RunRecord& run) {
  std::vector<double> out;
  out.reserve(run.steps.size());
  for (const auto& step : run.steps) out.push_back(min_separation_at(step).gap_m);
  return out;
}

std::vector<bool> lane_change_plans(const record::RunRecord& run, std::size_t mev) {
  std::vector<bool> out;
  const auto& road = run.scenario.road;
  for (const auto& st : run.steps) {
    const auto& v = st.vehicles[mev];
    out.push_back(v.planned && !v.planned->points.empty() &&
                  road.lane_at(v.planned->points.back().y) != road.lane_at(v.state.y));
  }
  return out;
}

int plan_flips(const std::vector<bool>& plans) {
  int n = 0;
  for (std::size_t k = 1; k < plans.size(); ++k) n += plans[k] != plans[k - 1];
  return n;
}

RunMetrics compute_metrics(const record::RunRecord& run) {
  const std::string where = fmt::format("run '{}'", run.scenario.name);
  if (run.steps.empty()) throw InputError(where, "the run record has no steps");
  const auto& first = run.steps.front().vehicles;
  const auto& last = run.steps.back().vehicles;
  if (first.size() != last.size()) {
    throw InputError(where, fmt::format("step 0 has {} vehicles but the last step has {}",
                                        first.size(), last.size()));
  }
  RunMetrics m;
  m.steps = static_cast<int>(run.steps.size());
  m.collisions = static_cast<int>(run.collisions.size());
  m.collision_cost = run.outcome.collision_cost;
  m.halting_cost = run.outcome.halting_cost;
  m.score = run.outcome.score;
  m.min_separation = min_separation(run);
  const std::vector<MevCriticality> criticality = mev_criticality(run);
  m.criticality = run_criticality(criticality);
  for (std::size_t i = 0; i < first.size(); ++i) {
    const auto& a = first[i];
    const auto& b = last[i];
    if (a.spec.id != b.spec.id) {
      throw InputError(where, fmt::format("vehicle {} is '{}' at step 0 but '{}' at the last step",
                                          i, a.spec.id, b.spec.id));
    }
    if (a.spec.kind == record::VehicleKind::kHdv) {
      ++m.hdvs;
      continue;
    }
    ++m.mevs;
    MevOutcome o;
    o.id = a.spec.id;
    o.initial_speed = a.state.speed;
    o.final_speed = b.state.speed;
    if (std::abs(a.state.speed) > 1e-9) o.speed_kept = b.state.speed / a.state.speed;
    o.start_lane = run.scenario.road.lane_at(a.state.y);
    o.end_lane = run.scenario.road.lane_at(b.state.y);
    o.collided =
        std::any_of(run.collisions.begin(), run.collisions.end(),
                    [&](const record::CollisionRecord& c) { return c.a == o.id || c.b == o.id; });
    o.plan_flips = plan_flips(lane_change_plans(run, i));
    if (m.mev.size() < criticality.size()) o.criticality = criticality[m.mev.size()].measures;
    o.passed = true;
    for (std::size_t j = 0; j < first.size(); ++j) {
      if (first[j].spec.kind == record::VehicleKind::kHdv && first[j].state.x > a.state.x &&
          last[j].state.x >= b.state.x)
        o.passed = false;
    }
    if (o.changed_lane()) ++m.lane_changes;
    m.max_plan_flips = std::max(m.max_plan_flips, o.plan_flips);
    m.mevs_passed += o.passed;
    m.mev.push_back(std::move(o));
  }
  // Every cooperating MEV receives every other's broadcast from step 0 on.
  long receivers = 0;
  for (const auto& v : first)
    receivers += v.spec.kind == record::VehicleKind::kMev && v.spec.cooperating();
  for (const auto& st : run.steps) {
    for (const auto& v : st.vehicles) {
      if (v.spec.kind != record::VehicleKind::kMev || !v.spec.cooperating()) continue;
      m.messages += receivers - 1;
      m.lost_messages += static_cast<long>(v.lost_by.size());
    }
  }
  return m;
}

std::string outcome_line(const std::string& name, const RunMetrics& m) {
  std::string speeds;
  for (const auto& o : m.mev) {
    speeds +=
        o.speed_kept ? fmt::format(" {} {:.2f}", o.id, *o.speed_kept) : fmt::format(" {} -", o.id);
  }
  const std::string gap = std::isfinite(m.min_separation.gap_m)
                              ? fmt::format("{:.2f} m", m.min_separation.gap_m)
                              : std::string("-");
  // Names and ids come from the scenario: printed on a terminal, they must not carry a
  // newline or an escape sequence.
  return escape_control(fmt::format(
      "{}: {} collision{} (cost {:.1f}), speed kept{}, {} lane change{}, min gap {}, score {:.2f}",
      name, m.collisions, m.collisions == 1 ? "" : "s", m.collision_cost,
      speeds.empty() ? " -" : speeds, m.lane_changes, m.lane_changes == 1 ? "" : "s", gap,
      m.score));
}

}  // namespace dvp::reports
