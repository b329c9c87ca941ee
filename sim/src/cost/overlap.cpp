#include <algorithm>
#include <cmath>

#include "terms.hpp"

namespace dvp::sim::cost {

double overlap(std::span<const TrajectoryPoint> own, const Track& other, double weight,
               const OverlapThresholds& t) {
  if (weight == 0.0) return 0.0;
  const double max_d2 = t.max_distance_m * t.max_distance_m;
  const double min_d2 = t.epsilon_m * t.epsilon_m;
  double held = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < own.size(); ++i) {
    const double dx = own[i].state.x - other.points[i].x;
    const double dy = own[i].state.y - other.points[i].y;
    const double d2 = dx * dx + dy * dy;
    if (d2 <= max_d2 && std::abs(dy) <= t.max_lateral_m) held = std::max(held, 1.0 / std::max(d2, min_d2));
    sum += held;
  }
  return weight * sum;
}

}  // namespace dvp::sim::cost
