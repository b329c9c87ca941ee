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
};

// Fills `planned` and `desired` (cleared first, reused without allocating once sized)
// for the vehicle at `self` among `seen` (its own entry is skipped). MEVs without a
// message yet (step 0) are not avoided.
void opponents_for(std::span<const Seen> seen, std::size_t self, const Weights& w, std::vector<Opponent>& planned,
                   std::vector<Opponent>& desired);

}  // namespace dvp::sim::cost
