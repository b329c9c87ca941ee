#pragma once
// III.I: constraint violations, a weight for every point that breaks a limit.
#include <cmath>
#include <span>

#include "own_sums.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

// The limits (weights.toml's max_forward_accel, max_braking_decel, min_speed, max_yaw_rate).
struct ConstraintLimits {
  double max_forward_accel;  // m/s^2
  double max_braking_decel;  // m/s^2
  double min_speed;          // m/s
  double max_yaw_rate;       // rad/s
};

inline void add_violation(OwnSums& s, const TrajectoryPoint& p, const ConstraintLimits& l) {
  const auto& v = p.state;
  s.violations += (v.accel > l.max_forward_accel || v.accel < -l.max_braking_decel ||
                   v.speed < l.min_speed || std::abs(v.yaw_rate) > l.max_yaw_rate);
}

// weight for every point that breaks any limit.
double constraints(std::span<const TrajectoryPoint> own, const ConstraintLimits& limits,
                   double weight);

}  // namespace dvp::sim::cost
