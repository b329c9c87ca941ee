#include "opponents.hpp"

namespace dvp::sim::cost {

void opponents_for(std::span<const Seen> seen, std::size_t self, const Weights& w, std::vector<Opponent>& planned,
                   std::vector<Opponent>& desired) {
  planned.clear();
  desired.clear();
  for (std::size_t j = 0; j < seen.size(); ++j) {
    const Seen& s = seen[j];
    if (j == self) continue;
    if (s.kind == VehicleKind::kHdv) {
      const Opponent o{s.hdv, w.overlap_hdv, w.collision_hdv};
      planned.push_back(o);
      desired.push_back(o);
    } else if (s.importance) {
      // III.C: the sender's importance K scales both desired-trajectory weights.
      const Opponent d{s.desired, w.overlap_desired * *s.importance, w.collision_desired * *s.importance};
      planned.push_back({s.planned, w.overlap_planned, w.collision_mev});
      planned.push_back(d);
      desired.push_back(d);
    }
  }
}

}  // namespace dvp::sim::cost
