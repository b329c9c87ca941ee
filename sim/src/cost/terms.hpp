#pragma once
// The cost terms of paper III, one function each. Each takes the candidate's predicted
// points (`own`, at t + (i+1) dt) and returns its weighted contribution; the planner sums
// them (total.cpp). None allocates.
#include <span>

#include "dvp/sim/scenario.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

// III.A's thresholds (weights.toml's overlap_epsilon_m, _max_distance_m, _max_lateral_m).
struct OverlapThresholds {
  double epsilon_m;       // floor on the distance
  double max_distance_m;  // centre distance beyond which a point costs nothing
  double max_lateral_m;   // |dy| beyond which a point costs nothing
};

// III.A, eq. (1): weight * sum_i h_i with h_i = max_{j<=i} 1/d_j^2 (the max-hold trick:
// a close approach keeps counting for the rest of the horizon).
double overlap(std::span<const TrajectoryPoint> own, const Track& other, double weight,
               const OverlapThresholds& thresholds);

// III.B, eq. (2): weight * (|v_A - v_B|^2 + v_min^2 / 4) at the first matched time at
// which the rectangles overlap (each length and width grown by `inflation_m`); 0 if
// they never do. Counted once per pair.
double collision(std::span<const TrajectoryPoint> own, double own_half_length_m, double own_half_width_m,
                 const Track& other, double weight, double inflation_m);

// Eq. (2) for two states (used both by `collision` and for scoring real collisions).
double collision_severity(double vax, double vay, double vbx, double vby);

// III.C, eq. (3): K = 1 - C(desired) / C(planned), clamped to [0, 1] (0 when the planned
// cost is not positive).
double importance(double desired_cost, double planned_cost);

// III.D, eq. (4): weight * sum c_a^2.
double long_jerk(std::span<const TrajectoryPoint> own, double weight);
// III.D, eq. (5): weight * sum a*v over points where a and v have the same sign.
double forward_accel(std::span<const TrajectoryPoint> own, double weight);
// III.E, eq. (6): weight * sum c_s^2.
double lat_jerk(std::span<const TrajectoryPoint> own, double weight);
// III.F: weight * sum max(0, -(vx_i - vx_{i-1}) / dt), deceleration along +x only;
// `start_vx` is the x-velocity before the first point.
double progress(std::span<const TrajectoryPoint> own, double start_vx, double dt_s, double weight);
// III.G: weight * sum (y - nearest lane centre)^2; no lane is preferred.
double lane_keeping(std::span<const TrajectoryPoint> own, const Road& road, double weight);
// III.H: weight * sum e^2 with e how far y is beyond [y_min + w/2, y_max - w/2]
// (width only, not orientation).
double road_keeping(std::span<const TrajectoryPoint> own, const Road& road, double width_m, double weight);

// III.I's limits (weights.toml's max_forward_accel, max_braking_decel, min_speed, max_yaw_rate).
struct ConstraintLimits {
  double max_forward_accel;  // m/s^2
  double max_braking_decel;  // m/s^2
  double min_speed;          // m/s
  double max_yaw_rate;       // rad/s
};
// III.I: weight for every point that breaks any limit.
double constraints(std::span<const TrajectoryPoint> own, const ConstraintLimits& limits, double weight);

}  // namespace dvp::sim::cost
