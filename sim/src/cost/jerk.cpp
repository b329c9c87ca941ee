#include "jerk.hpp"

namespace dvp::sim::cost {

double long_jerk(std::span<const TrajectoryPoint> own, double weight) {
  OwnSums s;
  for (const auto& p : own) add_long_jerk(s, p);
  return weight * s.long_jerk;
}

double lat_jerk(std::span<const TrajectoryPoint> own, double weight) {
  OwnSums s;
  for (const auto& p : own) add_lat_jerk(s, p);
  return weight * s.lat_jerk;
}

}  // namespace dvp::sim::cost
