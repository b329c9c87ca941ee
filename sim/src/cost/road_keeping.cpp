#include <algorithm>

#include "terms.hpp"

namespace dvp::sim::cost {

double road_keeping(std::span<const TrajectoryPoint> own, const Road& road, double width_m, double weight) {
  const double lo = road.y_min_m() + width_m / 2, hi = road.y_max_m() - width_m / 2;
  double sum = 0.0;
  for (const auto& p : own) {
    const double e = std::max(0.0, lo - p.state.y) + std::max(0.0, p.state.y - hi);
    sum += e * e;
  }
  return weight * sum;
}

}  // namespace dvp::sim::cost
