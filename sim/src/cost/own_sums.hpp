#pragma once
// The running sums of the own-trajectory terms (III.D-III.I) through some point. Each
// term adds one point with its `add_...` function (its own file), so total.cpp can keep
// the sums after every point and sum a candidate that differs only from some point on
// again from there, bit for bit (docs/design.md#exact-shortcuts-in-the-cost).
namespace dvp::sim::cost {

struct OwnSums {
  double long_jerk = 0.0, forward_accel = 0.0, lat_jerk = 0.0;
  double progress_prev_vx = 0.0,
         progress_lost = 0.0;  // III.F: the x-velocity before the next point
  double speed_deficit = 0.0;
  double lane_keeping = 0.0, road_keeping = 0.0;
  double stickiness = 0.0;
  int violations = 0;
};

}  // namespace dvp::sim::cost
