#pragma once
// II.A: whom an MEV's two optimisations avoid, and with which weights. The *planned*
// trajectory avoids HDVs (II.F), other MEVs' planned trajectories (strongly) and their
// desired ones (weakly, scaled by the sender's importance K, III.C); the *desired*
// trajectory avoids HDVs and others' desired trajectories only.
#include <optional>
#include <span>
#include <vector>

#include "total.hpp"

namespace dvp::sim::cost {

// What a receiver knows of one other actor this step.
struct Seen {
  VehicleKind kind = VehicleKind::kHdv;
  const Track* hdv = nullptr;      // HDVs: the forecast from its sensed state
  const Track* planned = nullptr;  // MEVs with a message: their broadcast trajectories
  const Track* desired = nullptr;
  std::optional<double> importance;  // MEVs: K from their message; none, no message
  int lane = 0;                      // the lane it was sensed in (lane priority)
};

// IV.C.2's lane priority: the factor on a receiver's weights for a sender's
// planned and desired trajectories. Lane 0 (lowest y) is the legal slow lane, whose vehicles brake
// most readily: a receiver gives way (1 + p) times as strongly to a sender in a higher
// lane, and 1 / (1 + p) times to one in a lower lane; 1 in the same lane or with p = 0.
double lane_priority_factor(int receiver_lane, int sender_lane, double lane_priority);

// Fills `planned` and `desired` (cleared first, reused without allocating once sized)
// for the vehicle at `self` among `seen` (its own entry is skipped). MEVs without a
// message yet (step 0) are not avoided. `first_planned` and `first_desired`, when given,
// get where each actor's opponents start in each list (and the lists' sizes last), for
// CostContext::first.
void opponents_for(std::span<const Seen> seen, std::size_t self, const Weights& w,
                   double lane_priority, std::vector<Opponent>& planned,
                   std::vector<Opponent>& desired, std::vector<int>* first_planned = nullptr,
                   std::vector<int>* first_desired = nullptr);

}  // namespace dvp::sim::cost
