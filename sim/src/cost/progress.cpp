#include <algorithm>

#include "terms.hpp"

namespace dvp::sim::cost {

double progress(std::span<const TrajectoryPoint> own, double start_vx, double dt_s, double weight) {
  double prev = start_vx, lost = 0.0;
  for (const auto& p : own) {
    const double vx = p.state.speed * p.cos_h;
    lost += std::max(0.0, prev - vx);
    prev = vx;
  }
  return weight * lost / dt_s;
}

}  // namespace dvp::sim::cost
