#include "lane_keeping.hpp"

#include <limits>

namespace dvp::sim::cost {

LaneCentres lane_centres(const Road& road) {
  LaneCentres l;
  l.lanes = std::clamp(road.lanes, 1, kMostLanes);
  for (int k = 0; k < l.lanes; ++k) l.centre[static_cast<std::size_t>(k)] = road.lane_centre_m(k);
  for (int k = 1; k < l.lanes; ++k) {
    // From the boundary's nearest double, a few ulps at most to the first y in lane k.
    constexpr double kUp = std::numeric_limits<double>::infinity(), kDown = -kUp;
    double y = k * road.lane_width_m;
    while (road.lane_at(y) < k) y = std::nextafter(y, kUp);
    while (road.lane_at(std::nextafter(y, kDown)) >= k) y = std::nextafter(y, kDown);
    l.start[static_cast<std::size_t>(k)] = y;
  }
  return l;
}

double lane_keeping(std::span<const TrajectoryPoint> own, const Road& road, double weight) {
  OwnSums s;
  const LaneCentres lanes = lane_centres(road);
  for (const auto& p : own) add_lane_keeping(s, p, lanes);
  return weight * s.lane_keeping;
}

}  // namespace dvp::sim::cost
