#pragma once
// The full cost of one candidate (paper III: "an arithmetic sum of the components").
#include <span>
#include <vector>

#include "terms.hpp"

namespace dvp::sim::cost {

// Another actor's trajectory with the weights this planner gives it: HDVs
// (overlap_hdv, collision_hdv), other MEVs' planned trajectories (overlap_planned,
// collision_mev) or their desired ones (overlap_desired and collision_desired, times
// the sender's importance K, III.C).
struct Opponent {
  const Track* track = nullptr;
  double overlap_weight = 0.0;
  double collision_weight = 0.0;
};

struct CostContext {
  VehicleState start;
  double phase_s = 0.0;  // time into the current control period (Prediction::block_of)
  double length_m = 4.0;
  double width_m = 1.8;
  Prediction prediction;
  Road road;
  Weights weights;
  std::span<const Opponent> opponents;
};

// Predicts the candidate into `scratch` (reused, no allocation once sized) and sums
// every term.
double total(const CostContext& context, std::span<const Controls> blocks, std::vector<TrajectoryPoint>& scratch);

}  // namespace dvp::sim::cost
