#include <algorithm>
#include <cmath>

#include "terms.hpp"

namespace dvp::sim::cost {

double lane_keeping(std::span<const TrajectoryPoint> own, const Road& road, double weight) {
  double sum = 0.0;
  for (const auto& p : own) {
    const double e = p.state.y - road.lane_centre_m(road.lane_at(p.state.y));
    sum += e * e;
  }
  return weight * sum;
}

}  // namespace dvp::sim::cost
