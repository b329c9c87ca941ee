#include "terms.hpp"

namespace dvp::sim::cost {

double lane_keeping(std::span<const TrajectoryPoint> own, const Road& road, double weight) {
  OwnSums s;
  for (const auto& p : own) add_lane_keeping(s, p, road);
  return weight * s.lane_keeping;
}

}  // namespace dvp::sim::cost
