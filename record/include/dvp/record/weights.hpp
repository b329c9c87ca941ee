#pragma once
// Cost-function weights and thresholds (paper III). Defaults live in
// scenarios/weights.toml (embedded into the build); a scenario's [weights] table
// overrides single keys. Every field is documented in that file.
#include <concepts>
#include <string_view>
#include <type_traits>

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

// Every field with its key in weights.toml / run.json, in file order. Used by the
// loader (unknown keys are errors) and the writer, so the list exists once.
template <typename W, typename F>
requires std::same_as<std::remove_const_t<W>, Weights>
void for_each_weight(W& w, F&& f) {
  f("overlap_hdv", w.overlap_hdv);
  f("overlap_planned", w.overlap_planned);
  f("overlap_desired", w.overlap_desired);
  f("overlap_epsilon_m", w.overlap_epsilon_m);
  f("overlap_max_distance_m", w.overlap_max_distance_m);
  f("overlap_max_lateral_m", w.overlap_max_lateral_m);
  f("collision_hdv", w.collision_hdv);
  f("collision_mev", w.collision_mev);
  f("collision_desired", w.collision_desired);
  f("collision_tolerance_m", w.collision_tolerance_m);
  f("long_jerk", w.long_jerk);
  f("forward_accel", w.forward_accel);
  f("lat_jerk", w.lat_jerk);
  f("progress", w.progress);
  f("speed_deficit", w.speed_deficit);
  f("lane_keeping", w.lane_keeping);
  f("road_keeping", w.road_keeping);
  f("constraint_violation", w.constraint_violation);
  f("max_forward_accel", w.max_forward_accel);
  f("max_braking_decel", w.max_braking_decel);
  f("min_speed", w.min_speed);
  f("max_yaw_rate", w.max_yaw_rate);
  f("halting", w.halting);
}

// Weights added after run records froze their weights block: written into run.json only
// when on, and read as off when absent, so the records of runs without them keep their
// bytes.
inline bool weight_recorded_only_when_on(std::string_view key) { return key == "speed_deficit"; }

}  // namespace dvp::record
