#include "dvp/sim/behaviour.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dvp::sim {
namespace {

std::size_t index_of(const RunRecord& run, const std::string& id) {
  const auto& v = run.steps.front().vehicles;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].spec.id == id) return i;
  }
  throw std::runtime_error(fmt::format("{}: no vehicle '{}'", run.scenario.name, id));
}

const VehicleRecord& at(const RunRecord& run, int step, const std::string& id) {
  return run.steps.at(static_cast<std::size_t>(step)).vehicles[index_of(run, id)];
}

const TrajectoryRecord& trajectory(const VehicleRecord& v, bool planned) {
  const auto& t = planned ? v.planned : v.desired;
  if (!t || t->points.size() < 2) throw std::runtime_error(fmt::format("'{}' has no trajectory", v.spec.id));
  return *t;
}

std::vector<std::string> mev_ids(const RunRecord& run) {
  std::vector<std::string> ids;
  for (const auto& v : run.steps.front().vehicles) {
    if (v.spec.kind == VehicleKind::kMev) ids.push_back(v.spec.id);
  }
  return ids;
}

double min_over_run(const RunRecord& run, const std::string& id, double (*f)(const VehicleRecord&, const VehicleRecord&)) {
  double m = INFINITY;
  const auto& first = at(run, 0, id);
  for (std::size_t k = 0; k < run.steps.size(); ++k) m = std::min(m, f(first, at(run, static_cast<int>(k), id)));
  return m;
}
double min_accel(const RunRecord& run, const std::string& id) {
  return min_over_run(run, id, [](const VehicleRecord&, const VehicleRecord& v) { return v.state.accel; });
}
double max_abs_dy(const RunRecord& run, const std::string& id) {
  return -min_over_run(run, id, [](const VehicleRecord& a, const VehicleRecord& v) { return -std::abs(v.state.y - a.state.y); });
}

struct Checks {
  std::vector<BehaviourCheck> list;
  void add(std::string name, double measured, bool pass) { list.push_back({std::move(name), measured, pass}); }
  void at_least(std::string name, double measured, double bound) { add(std::move(name), measured, measured >= bound); }
  void at_most(std::string name, double measured, double bound) { add(std::move(name), measured, measured <= bound); }
};

void no_collision(Checks& c, const RunRecord& run) {
  c.at_most("run to the end: no collision (count)", static_cast<double>(run.collisions.size()), 0);
}

double x_of(const RunRecord& run, int step, const std::string& id) { return at(run, step, id).state.x; }

// M1 beyond the obstacle by >= 4 m at the end (the obstacle is the first HDV).
void passes_obstacle(Checks& c, const RunRecord& run) {
  const int last = static_cast<int>(run.steps.size()) - 1;
  std::string obstacle;
  for (const auto& v : run.steps.front().vehicles) {
    if (v.spec.kind == VehicleKind::kHdv) {
      obstacle = v.spec.id;
      break;
    }
  }
  c.at_least("run to the end: M1 x beyond the obstacle (m) >= 4", x_of(run, last, "M1") - x_of(run, last, obstacle), 4.0);
}

void fig1(Checks& c, const RunRecord& run, bool full) {
  if (!full) {
    c.at_most("step 0: M1 planned |dy| (m) <= 0.3", std::abs(trajectory_dy(run, 0, "M1", true)), 0.3);
    c.at_most("step 0: M2 planned |dy| (m) <= 0.3", std::abs(trajectory_dy(run, 0, "M2", true)), 0.3);
    c.at_least("step 1: M1 desired dy (m) >= +1.0", trajectory_dy(run, 1, "M1", false), 1.0);
    c.at_most("step 1: M1 planned |dy| (m) <= 0.5", std::abs(trajectory_dy(run, 1, "M1", true)), 0.5);
    c.at_most("step 1: M1 planned end speed (m/s) <= 13", trajectory_end_speed(run, 1, "M1", true), 13.0);
    c.at_most("step 1: M2 planned |dy| (m) <= 0.3", std::abs(trajectory_dy(run, 1, "M2", true)), 0.3);
    c.at_least("step 2: M2 planned dy (m) >= +1.0", trajectory_dy(run, 2, "M2", true), 1.0);
    c.at_least("step 3: M1 planned dy (m) >= +1.0", trajectory_dy(run, 3, "M1", true), 1.0);
  }
  no_collision(c, run);
  passes_obstacle(c, run);
}

void fig2(Checks& c, const RunRecord& run, bool full) {
  if (!full) {
    for (const char* id : {"M1", "M2", "M3"}) {
      c.at_least(fmt::format("step 6: {} planned dy (m) >= +1.0", id), trajectory_dy(run, 6, id, true), 1.0);
    }
  }
  no_collision(c, run);
  passes_obstacle(c, run);
}

void fig3(Checks& c, const RunRecord& run) {
  const int last = static_cast<int>(run.steps.size()) - 1;
  c.at_most("M1 minimum acceleration (m/s^2) <= -6", min_accel(run, "M1"), -6.0);
  c.at_most("M1 final speed (m/s) < 0.5", at(run, last, "M1").state.speed, 0.4999);
  no_collision(c, run);
  c.at_most("M2 max |y - y0| (m) <= 1.0", max_abs_dy(run, "M2"), 1.0);
  c.at_most("M3 max |y - y0| (m) <= 1.0", max_abs_dy(run, "M3"), 1.0);
}

void fig4(Checks& c, const RunRecord& run) {
  const int last = static_cast<int>(run.steps.size()) - 1;
  no_collision(c, run);
  int kept = 0, kept_and_changed = 0, brake_and_steer = 0;
  for (const auto& id : mev_ids(run)) {
    const auto& a = at(run, 0, id);
    const auto& b = at(run, last, id);
    const bool k = b.state.speed >= 0.9 * a.state.speed;
    kept += k;
    kept_and_changed += k && run.scenario.road.lane_at(a.state.y) != run.scenario.road.lane_at(b.state.y);
    brake_and_steer += min_accel(run, id) <= -5.0 && max_abs_dy(run, id) >= 0.5;
  }
  c.at_least("MEVs ending at >= 90% of initial speed (count) >= 3", kept, 3);
  c.at_least("of those, in a different lane at the end (count) >= 1", kept_and_changed, 1);
  c.at_least("MEVs that brake (<= -5 m/s^2) and steer (>= 0.5 m) (count) >= 2", brake_and_steer, 2);
}

// Issue 3's "gap" choice: planned trajectory moves >= 1.0 m toward lane 1 or ends in it.
std::vector<bool> gap_choices(const RunRecord& run, const std::string& id) {
  std::vector<bool> gap;
  const double centre = run.scenario.road.lane_centre_m(1);
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    const auto& v = at(run, static_cast<int>(k), id);
    const double end_y = trajectory(v, true).points.back().y;
    const double toward = (end_y - v.state.y) * (centre > v.state.y ? 1.0 : -1.0);
    gap.push_back(toward >= 1.0 || run.scenario.road.lane_at(end_y) == 1);
  }
  return gap;
}

int flips(const std::vector<bool>& choice) {
  int n = 0;
  for (std::size_t k = 1; k < choice.size(); ++k) n += choice[k] != choice[k - 1];
  return n;
}

void fig5_symmetric(Checks& c, const RunRecord& run) {
  const auto a = gap_choices(run, "M1"), b = gap_choices(run, "M2");
  // Longest run of consecutive steps over which both MEVs flip at every step.
  int best = 1, current = 1;
  for (std::size_t k = 1; k < a.size(); ++k) {
    current = (a[k] != a[k - 1] && b[k] != b[k - 1]) ? current + 1 : 1;
    best = std::max(best, current);
  }
  c.at_least("longest run of steps with both MEVs flipping every step >= 6", best, 6);
}

void fig5_offset(Checks& c, const RunRecord& run) {
  no_collision(c, run);
  // The lead (M2, 5 m ahead in lane 2) enters lane 1 first: the first step its centre
  // is in lane 1 comes before M1's (M1 never entering counts as later).
  auto first_in_lane1 = [&](const std::string& id) {
    for (std::size_t k = 0; k < run.steps.size(); ++k) {
      if (run.scenario.road.lane_at(at(run, static_cast<int>(k), id).state.y) == 1) return static_cast<double>(k);
    }
    return static_cast<double>(run.steps.size());
  };
  const double lead = first_in_lane1("M2"), other = first_in_lane1("M1");
  c.add("lead MEV M2 enters lane 1 first (step)", lead, lead < static_cast<double>(run.steps.size()) && lead < other);
  c.at_most("M1 choice flips <= 2", flips(gap_choices(run, "M1")), 2);
  c.at_most("M2 choice flips <= 2", flips(gap_choices(run, "M2")), 2);
}

// Issue 17: the same race with IV.C.2's remedies on resolves: one MEV takes the gap, the
// other gives way behind its obstruction, and neither flips more than twice (the first
// change of plan, into the gap, counts as one).
void fig5_mitigated(Checks& c, const RunRecord& run) {
  no_collision(c, run);
  c.at_most("M1 choice flips <= 2", flips(gap_choices(run, "M1")), 2);
  c.at_most("M2 choice flips <= 2", flips(gap_choices(run, "M2")), 2);
  const int last = static_cast<int>(run.steps.size()) - 1;
  int through = 0;
  for (const auto& id : mev_ids(run)) through += at(run, last, id).state.x > 30.0;  // past the obstructions at 25 m
  c.add("exactly one MEV past the obstructions through the gap (count)", through, through == 1);
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

double trajectory_dy(const RunRecord& run, int step, const std::string& id, bool planned) {
  const auto& v = at(run, step, id);
  return trajectory(v, planned).points.back().y - v.state.y;
}

double trajectory_end_speed(const RunRecord& run, int step, const std::string& id, bool planned) {
  const auto& p = trajectory(at(run, step, id), planned).points;
  const auto& a = p[p.size() - 2];
  const auto& b = p.back();
  return std::hypot(b.x - a.x, b.y - a.y) / run.scenario.prediction.dt_s;
}

std::vector<BehaviourCheck> paper_checks(const RunRecord& run) {
  Checks c;
  const std::string& n = run.scenario.name;
  const bool full = n.ends_with("_full");
  if (starts_with(n, "fig1_two_mevs")) fig1(c, run, full);
  else if (starts_with(n, "fig2_three_mevs_4_lanes")) fig2(c, run, full);
  else if (starts_with(n, "fig3_three_mevs_3_lanes")) fig3(c, run);
  else if (starts_with(n, "fig4_five_mevs")) fig4(c, run);
  else if (n == "fig5_race_symmetric") fig5_symmetric(c, run);
  else if (n == "fig5_race_symmetric_mitigated") fig5_mitigated(c, run);
  else if (n == "fig5_race_offset_5m") fig5_offset(c, run);
  return c.list;
}

}  // namespace dvp::sim
