#include <cmath>

#include "terms.hpp"

namespace dvp::sim::cost {

double constraints(std::span<const TrajectoryPoint> own, const ConstraintLimits& l, double weight) {
  int violations = 0;
  for (const auto& p : own) {
    const auto& s = p.state;
    violations += (s.accel > l.max_forward_accel || s.accel < -l.max_braking_decel || s.speed < l.min_speed ||
                   std::abs(s.yaw_rate) > l.max_yaw_rate);
  }
  return weight * violations;
}

}  // namespace dvp::sim::cost
