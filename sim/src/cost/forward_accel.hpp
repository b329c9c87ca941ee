#pragma once
// III.D, eq. (5): forwards acceleration, a*v where a and v have the same sign.
#include <span>

#include "own_sums.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

inline void add_forward_accel(OwnSums& s, const TrajectoryPoint& p) {
  const double av = p.state.accel * p.state.speed;
  if (av > 0.0) s.forward_accel += av;
}

// III.D, eq. (5): weight * sum a*v over points where a and v have the same sign.
double forward_accel(std::span<const TrajectoryPoint> own, double weight);

}  // namespace dvp::sim::cost
