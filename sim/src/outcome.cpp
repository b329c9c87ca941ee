#include "outcome.hpp"

#include <set>

namespace dvp::sim {

Outcome score(const RunRecord& record) {
  Outcome o;
  if (record.steps.empty()) return o;
  const auto& first = record.steps.front().vehicles;
  const auto& last = record.steps.back().vehicles;
  std::set<std::string> mevs, scored;
  for (const auto& v : first) {
    if (v.spec.kind == VehicleKind::kMev) mevs.insert(v.spec.id);
  }
  // Collisions are recorded in time order, so the first one met per MEV is its first.
  for (const auto& c : record.collisions) {
    for (const auto* id : {&c.a, &c.b}) {
      if (mevs.count(*id) && scored.insert(*id).second) o.collision_cost += c.cost;
    }
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (first[i].spec.kind != VehicleKind::kMev) continue;
    const double dv = last[i].state.speed - first[i].state.speed;
    sum += dv * dv;
  }
  o.halting_cost = record.scenario.weights.halting * sum;
  o.score = o.collision_cost + o.halting_cost;
  return o;
}

}  // namespace dvp::sim
