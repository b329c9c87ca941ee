#include "total.hpp"

#include <cmath>

namespace dvp::sim::cost {

double total(const CostContext& c, std::span<const Controls> blocks, std::vector<TrajectoryPoint>& scratch) {
  predict(c.start, blocks, c.prediction, c.phase_s, scratch);
  const std::span<const TrajectoryPoint> own(scratch);
  const Weights& w = c.weights;
  double sum = long_jerk(own, w.long_jerk) + forward_accel(own, w.forward_accel) + lat_jerk(own, w.lat_jerk) +
               progress(own, c.start.speed * std::cos(c.start.heading), c.prediction.dt_s, w.progress) +
               lane_keeping(own, c.road, w.lane_keeping) + road_keeping(own, c.road, c.width_m, w.road_keeping) +
               constraints(own, {w.max_forward_accel, w.max_braking_decel, w.min_speed, w.max_yaw_rate},
                           w.constraint_violation);
  const OverlapThresholds thresholds{w.overlap_epsilon_m, w.overlap_max_distance_m, w.overlap_max_lateral_m};
  for (const auto& o : c.opponents) {
    sum += overlap(own, *o.track, o.overlap_weight, thresholds) +
           collision(own, c.length_m / 2, c.width_m / 2, *o.track, o.collision_weight, w.collision_tolerance_m);
  }
  return sum;
}

}  // namespace dvp::sim::cost
