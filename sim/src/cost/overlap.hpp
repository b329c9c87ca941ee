#pragma once
// III.A, eq. (1): trajectory overlap.
#include <span>

#include "trajectory.hpp"

namespace dvp::sim::cost {

// The thresholds (weights.toml's overlap_epsilon_m, _max_distance_m, _max_lateral_m).
struct OverlapThresholds {
  double epsilon_m;       // floor on the distance
  double max_distance_m;  // centre distance beyond which a point costs nothing
  double max_lateral_m;   // |dy| beyond which a point costs nothing
};

// weight * sum_i h_i with h_i = max_{j<=i} 1/d_j^2 (the max-hold trick: a close approach
// keeps counting for the rest of the horizon). Summed by pair_terms.
double overlap(std::span<const TrajectoryPoint> own, const Track& other, double weight,
               const OverlapThresholds& thresholds);

}  // namespace dvp::sim::cost
