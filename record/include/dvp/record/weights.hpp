#pragma once
// Cost-function weights and thresholds (paper III). Defaults live in
// scenarios/weights.toml (embedded into the build); a scenario's [weights] table
// overrides single keys. Every field is declared with its key, range and meaning in
// parameter_registry.hpp.

namespace dvp::record {

struct Weights {
  // III.A overlap, eq. (1): W * sum of max-held 1/d^2 (d in m -> 1/m^2).
  double overlap_hdv = 0.0;
  double overlap_planned = 0.0;
  double overlap_desired = 0.0;
  double overlap_epsilon_m = 0.0;
  double overlap_max_distance_m = 0.0;
  double overlap_max_lateral_m = 0.0;
  // III.B collision, eq. (2): W * (|v_A - v_B|^2 + v_min^2 / 4), once per pair.
  double collision_hdv = 0.0;
  double collision_mev = 0.0;
  double collision_desired = 0.0;
  double collision_tolerance_m = 0.0;
  // III.D-H
  double long_jerk = 0.0;
  double forward_accel = 0.0;
  double lat_jerk = 0.0;
  double progress = 0.0;
  double speed_deficit = 0.0;  // III.F carried over to the loss of speed itself (speed_deficit.cpp)
  double lane_keeping = 0.0;
  double road_keeping = 0.0;
  // III.I
  double constraint_violation = 0.0;
  double max_forward_accel = 0.0;
  double max_braking_decel = 0.0;
  double min_speed = 0.0;
  double max_yaw_rate = 0.0;
  // IV.B.2 eq. (7), scoring only.
  double halting = 0.0;
  friend bool operator==(const Weights&, const Weights&) = default;
};

}  // namespace dvp::record
