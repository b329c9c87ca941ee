#include "forward_accel.hpp"

namespace dvp::sim::cost {

double forward_accel(std::span<const TrajectoryPoint> own, double weight) {
  OwnSums s;
  for (const auto& p : own) add_forward_accel(s, p);
  return weight * s.forward_accel;
}

}  // namespace dvp::sim::cost
