#include "dvp/reports/criticality.hpp"

#include <algorithm>
#include <cmath>

namespace dvp::reports {
namespace {

void keep_min(std::optional<double>& into, double v) {
  if (!into || v < *into) into = v;
}

// Indices into step.vehicles of the MEVs, in scenario order.
std::vector<std::size_t> mev_indices(const record::RunRecord& run) {
  std::vector<std::size_t> out;
  if (run.steps.empty()) return out;
  const auto& first = run.steps.front().vehicles;  // what the steps hold, in scenario order
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (first[i].spec.kind == record::VehicleKind::kMev) out.push_back(i);
  }
  return out;
}

}  // namespace

std::vector<std::string> mev_ids(const record::RunRecord& run) {
  std::vector<std::string> out;
  for (const std::size_t i : mev_indices(run)) out.push_back(run.steps.front().vehicles[i].spec.id);
  return out;
}

std::vector<std::vector<StepCriticality>> criticality_over_time(const record::RunRecord& run) {
  const auto& sc = run.scenario;
  const std::vector<std::size_t> mev_index = mev_indices(run);
  std::vector<std::vector<StepCriticality>> out;
  out.reserve(run.steps.size());
  // Per step: every vehicle by (lane, x), so each MEV's leader is the next entry in its lane.
  std::vector<std::pair<std::pair<int, double>, std::size_t>> order;
  std::vector<std::size_t> rank;
  for (const auto& st : run.steps) {
    auto& now = out.emplace_back(mev_index.size());
    if (mev_index.empty()) continue;
    const auto& vs = st.vehicles;
    order.clear();
    for (std::size_t j = 0; j < vs.size(); ++j)
      order.push_back({{sc.road.lane_at(vs[j].state.y), vs[j].state.x}, j});
    std::sort(order.begin(), order.end());
    rank.assign(vs.size(), 0);
    for (std::size_t r = 0; r < order.size(); ++r) rank[order[r].second] = r;
    for (std::size_t m = 0; m < mev_index.size(); ++m) {
      const std::size_t i = mev_index[m];
      if (i >= vs.size() || vs[i].collided) continue;
      // The nearest vehicle in the lane whose rear is ahead of this one's front: one
      // alongside (overlapping along x, as in a lane change) is not ahead.
      const auto& me = vs[i];
      const record::VehicleRecord* ahead = nullptr;
      double gap = 0.0;
      for (std::size_t r = rank[i] + 1;
           r < order.size() && order[r].first.first == order[rank[i]].first.first; ++r) {
        const auto& o = vs[order[r].second];
        gap = o.state.x - me.state.x - (me.spec.length_m + o.spec.length_m) / 2;
        if (gap > 0) {
          ahead = &o;
          break;
        }
      }
      if (!ahead) continue;
      const double v = me.state.speed * std::cos(me.state.heading);
      const double v_ahead = ahead->state.speed * std::cos(ahead->state.heading);
      if (v > 0) now[m].thw_s = gap / v;
      if (v > v_ahead) now[m].ttc_s = gap / (v - v_ahead);
    }
  }
  return out;
}

std::vector<MevCriticality> mev_criticality(const record::RunRecord& run) {
  std::vector<MevCriticality> out;
  for (auto& id : mev_ids(run)) out.push_back({std::move(id), {}});
  for (const auto& step : criticality_over_time(run)) {
    for (std::size_t m = 0; m < step.size() && m < out.size(); ++m) {
      Criticality& c = out[m].measures;
      if (step[m].thw_s) keep_min(c.min_thw_s, *step[m].thw_s);
      if (step[m].ttc_s) {
        keep_min(c.min_ttc_s, *step[m].ttc_s);
        if (*step[m].ttc_s < kTtcThresholdS) c.ttc_below_s += run.scenario.dt_s;
      }
    }
  }
  return out;
}

Criticality run_criticality(const std::vector<MevCriticality>& mevs) {
  Criticality c;
  for (const auto& m : mevs) {
    if (m.measures.min_ttc_s) keep_min(c.min_ttc_s, *m.measures.min_ttc_s);
    if (m.measures.min_thw_s) keep_min(c.min_thw_s, *m.measures.min_thw_s);
    c.ttc_below_s += m.measures.ttc_below_s;
  }
  return c;
}

}  // namespace dvp::reports
