#include "road_keeping.hpp"

namespace dvp::sim::cost {

double road_keeping(std::span<const TrajectoryPoint> own, const Road& road, double width_m,
                    double weight) {
  OwnSums s;
  for (const auto& p : own)
    add_road_keeping(s, p, road.y_min_m() + width_m / 2, road.y_max_m() - width_m / 2);
  return weight * s.road_keeping;
}

}  // namespace dvp::sim::cost
