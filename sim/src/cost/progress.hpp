#pragma once
// III.F: maintaining progress, deceleration along +x only.
#include <algorithm>
#include <span>

#include "own_sums.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

inline void add_progress(OwnSums& s, const TrajectoryPoint& p) {
  const double vx = p.state.speed * p.cos_h;
  s.progress_lost += std::max(0.0, s.progress_prev_vx - vx);
  s.progress_prev_vx = vx;
}

// III.F: weight * sum max(0, -(vx_i - vx_{i-1}) / dt); `start_vx` is the x-velocity
// before the first point.
double progress(std::span<const TrajectoryPoint> own, double start_vx, double dt_s, double weight);

}  // namespace dvp::sim::cost
