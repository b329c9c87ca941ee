#pragma once
// III.F extended to the speed lost rather than its rate (off in the paper's weights).
#include <algorithm>
#include <span>

#include "own_sums.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

// `cruise` is the speed the vehicle keeps when nothing is in its way.
inline void add_speed_deficit(OwnSums& s, const TrajectoryPoint& p, double cruise) {
  const double d = std::max(0.0, cruise - p.state.speed * p.cos_h);
  s.speed_deficit += d * d;
}

// weight * sum max(0, cruise - vx)^2, how far the x-velocity falls short of the
// vehicle's cruise speed at each point ((m/s)^2).
double speed_deficit(std::span<const TrajectoryPoint> own, double cruise_mps, double weight);

}  // namespace dvp::sim::cost
