#include "progress.hpp"

namespace dvp::sim::cost {

double progress(std::span<const TrajectoryPoint> own, double start_vx, double dt_s, double weight) {
  OwnSums s;
  s.progress_prev_vx = start_vx;
  for (const auto& p : own) add_progress(s, p);
  return weight * s.progress_lost / dt_s;
}

}  // namespace dvp::sim::cost
