// Criteria on the broadcast plans (II.A): a trajectory at one step, and the gap-or-brake
// choice of the race in IV.C.2 (Fig. 5), whose oscillation shows as flips.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "criteria_kinds.hpp"

namespace dvp::record::criteria {
namespace {

// A plan "chooses the gap" when it moves at least this far toward the gap lane's centre
// or ends in the gap lane (IV.C.2: the MEVs either aim for the gap or brake).
constexpr double kGapMoveM = 1.0;

// Per step: whether the vehicle's planned trajectory chooses the gap lane. A step without
// a plan counts as not choosing it.
std::vector<bool> gap_choices(const RunRecord& run, std::size_t vehicle, int lane) {
  std::vector<bool> gap;
  const double centre = run.scenario.road.lane_centre_m(lane);
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    const auto& v = at(run, k, vehicle);
    if (!v.planned || v.planned->points.empty()) {
      gap.push_back(false);
      continue;
    }
    const double end_y = v.planned->points.back().y;
    const double toward = (end_y - v.state.y) * (centre > v.state.y ? 1.0 : -1.0);
    gap.push_back(toward >= kGapMoveM || run.scenario.road.lane_at(end_y) == lane);
  }
  return gap;
}

bool flips_at(const std::vector<bool>& choice, std::size_t k) { return choice[k] != choice[k - 1]; }

}  // namespace

CriterionResult trajectory(const Criterion& c, const RunRecord& run) {
  const std::string id = c.word("vehicle"), of = c.word("of"), measure = c.word("measure");
  const auto step = static_cast<std::size_t>(c.number("step"));
  const char* what = measure == "dy"       ? "dy (m)"
                     : measure == "abs_dy" ? "|dy| (m)"
                                           : "end speed (m/s)";
  const std::string description = fmt::format("step {}: {} {} {}", step, id, of, what);
  if (step >= run.steps.size()) {
    auto r = bounded(c, description, NAN);
    r.detail = fmt::format("the run has steps 0..{} only", run.steps.size() - 1);
    return r;
  }
  const auto& v = at(run, step, index_of(run, id));
  const auto& t = of == "planned" ? v.planned : v.desired;
  const std::size_t needed = measure == "end_speed" ? 2 : 1;
  if (!t || t->points.size() < needed) {
    auto r = bounded(c, description, NAN);
    r.detail = fmt::format("{} broadcast no {} trajectory at this step", id, of);
    return r;
  }
  const auto& p = t->points;
  double value = p.back().y - v.state.y;
  if (measure == "abs_dy") value = std::abs(value);
  if (measure == "end_speed") {
    const auto& a = p[p.size() - 2];
    value = std::hypot(p.back().x - a.x, p.back().y - a.y) / run.scenario.prediction.dt_s;
  }
  return bounded(c, description, value);
}

CriterionResult plan_flips(const Criterion& c, const RunRecord& run) {
  const std::string id = c.word("vehicle");
  const int lane = static_cast<int>(c.number("lane"));
  const auto choice = gap_choices(run, index_of(run, id), lane);
  int n = 0;
  for (std::size_t k = 1; k < choice.size(); ++k) n += flips_at(choice, k);
  return bounded(c, fmt::format("{} gap choice (lane {}) flips", id, lane), n);
}

// The run counts steps, the first included: both flipping at steps 1..5 is a run of 6.
CriterionResult flip_run(const Criterion& c, const RunRecord& run) {
  const auto ids = c.ids("vehicles");
  const int lane = static_cast<int>(c.number("lane"));
  std::vector<std::vector<bool>> choices;
  for (const auto& id : ids) choices.push_back(gap_choices(run, index_of(run, id), lane));
  int best = 1, current = 1;
  for (std::size_t k = 1; k < run.steps.size(); ++k) {
    const bool all = std::all_of(choices.begin(), choices.end(),
                                 [&](const auto& ch) { return flips_at(ch, k); });
    current = all ? current + 1 : 1;
    best = std::max(best, current);
  }
  return bounded(c,
                 fmt::format("longest run of steps with {} all flipping gap choice (lane {})",
                             joined(ids), lane),
                 best);
}

}  // namespace dvp::record::criteria
