#include "terms.hpp"

namespace dvp::sim::cost {

double long_jerk(std::span<const TrajectoryPoint> own, double weight) {
  double sum = 0.0;
  for (const auto& p : own) sum += p.controls.jerk * p.controls.jerk;
  return weight * sum;
}

double lat_jerk(std::span<const TrajectoryPoint> own, double weight) {
  double sum = 0.0;
  for (const auto& p : own) sum += p.controls.yaw_accel * p.controls.yaw_accel;
  return weight * sum;
}

}  // namespace dvp::sim::cost
