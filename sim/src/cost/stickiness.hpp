#pragma once
// IV.C.2's "stickiness": the memory of the trajectory chosen at the previous step, one of
// the paper's remedies for oscillation (off in the paper's weights).
#include <span>

#include "own_sums.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

// q is the point of the vehicle's own previous plan at the same time.
inline void add_stickiness(OwnSums& s, const TrajectoryPoint& p, const TrackPoint& q) {
  const double dx = p.state.x - q.x, dy = p.state.y - q.y;
  s.stickiness += dx * dx + dy * dy;
}

// weight * sum_i |p_i - q_i|^2 with q_i the vehicle's own previous trajectory of the
// same mode, time-aligned to this plan's points (m^2).
double stickiness(std::span<const TrajectoryPoint> own, const Track& previous, double weight);

}  // namespace dvp::sim::cost
