#include "speed_deficit.hpp"

namespace dvp::sim::cost {

double speed_deficit(std::span<const TrajectoryPoint> own, double cruise_mps, double weight) {
  OwnSums s;
  for (const auto& p : own) add_speed_deficit(s, p, cruise_mps);
  return weight * s.speed_deficit;
}

}  // namespace dvp::sim::cost
