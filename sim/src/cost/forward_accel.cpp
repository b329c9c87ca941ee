#include "terms.hpp"

namespace dvp::sim::cost {

double forward_accel(std::span<const TrajectoryPoint> own, double weight) {
  double sum = 0.0;
  for (const auto& p : own) {
    const double av = p.state.accel * p.state.speed;
    if (av > 0.0) sum += av;
  }
  return weight * sum;
}

}  // namespace dvp::sim::cost
