#include "stickiness.hpp"

namespace dvp::sim::cost {

double stickiness(std::span<const TrajectoryPoint> own, const Track& previous, double weight) {
  OwnSums s;
  for (std::size_t i = 0; i < own.size() && i < previous.points.size(); ++i)
    add_stickiness(s, own[i], previous.points[i]);
  return weight * s.stickiness;
}

}  // namespace dvp::sim::cost
