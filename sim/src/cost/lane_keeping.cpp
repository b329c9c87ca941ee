#include <algorithm>
#include <cmath>

#include "terms.hpp"

namespace dvp::sim::cost {

double lane_keeping(std::span<const TrajectoryPoint> own, const Road& road, double weight) {
  const double w = road.lane_width_m;
  double sum = 0.0;
  for (const auto& p : own) {
    // Nearest lane centre, lanes clamped to the road so a point off the road is
    // measured to the outermost lane.
    const double lane = std::clamp(std::floor(p.state.y / w), 0.0, road.lanes - 1.0);
    const double e = p.state.y - (lane + 0.5) * w;
    sum += e * e;
  }
  return weight * sum;
}

}  // namespace dvp::sim::cost
