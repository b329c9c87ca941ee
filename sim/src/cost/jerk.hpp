#pragma once
// III.D, eq. (4) and III.E, eq. (6): the squared changes of the two controls.
#include <span>

#include "own_sums.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

inline void add_long_jerk(OwnSums& s, const TrajectoryPoint& p) {
  s.long_jerk += p.controls.jerk * p.controls.jerk;
}
inline void add_lat_jerk(OwnSums& s, const TrajectoryPoint& p) {
  s.lat_jerk += p.controls.yaw_accel * p.controls.yaw_accel;
}

// III.D, eq. (4): weight * sum c_a^2.
double long_jerk(std::span<const TrajectoryPoint> own, double weight);
// III.E, eq. (6): weight * sum c_s^2.
double lat_jerk(std::span<const TrajectoryPoint> own, double weight);

}  // namespace dvp::sim::cost
