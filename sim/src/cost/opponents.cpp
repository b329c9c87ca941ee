#include "opponents.hpp"

namespace dvp::sim::cost {

double lane_priority_factor(int receiver_lane, int sender_lane, double lane_priority) {
  if (lane_priority == 0.0 || receiver_lane == sender_lane) return 1.0;
  return sender_lane > receiver_lane ? 1.0 + lane_priority : 1.0 / (1.0 + lane_priority);
}

void opponents_for(std::span<const Seen> seen, std::size_t self, const Weights& w,
                   double lane_priority, std::vector<Opponent>& planned,
                   std::vector<Opponent>& desired, std::vector<int>* first_planned,
                   std::vector<int>* first_desired) {
  planned.clear();
  desired.clear();
  if (first_planned) first_planned->clear();
  if (first_desired) first_desired->clear();
  for (std::size_t j = 0; j <= seen.size(); ++j) {
    if (first_planned) first_planned->push_back(static_cast<int>(planned.size()));
    if (first_desired) first_desired->push_back(static_cast<int>(desired.size()));
    if (j == seen.size()) break;
    const Seen& s = seen[j];
    if (j == self) continue;
    if (s.kind == VehicleKind::kHdv) {
      const Opponent o{s.hdv, w.overlap_hdv, w.collision_hdv};
      planned.push_back(o);
      desired.push_back(o);
    } else if (s.importance) {
      // III.C: the sender's importance K scales both desired-trajectory weights.
      const double f = lane_priority_factor(seen[self].lane, s.lane, lane_priority);
      const Opponent d{s.desired, w.overlap_desired * *s.importance * f,
                       w.collision_desired * *s.importance * f, Opponent::Source::kDesired};
      planned.push_back({s.planned, w.overlap_planned * f, w.collision_mev * f,
                         Opponent::Source::kPlanned});  // f = 1: exact
      planned.push_back(d);
      desired.push_back(d);
    }
  }
}

}  // namespace dvp::sim::cost
