#pragma once
// II.B.1 kinematic vehicle: params (VehicleSpec, never change) apart from state
// (VehicleState, a small plain struct), as MuJoCo separates mjModel from mjData.
#include <optional>
#include <string>
#include <string_view>

namespace dvp::record {

enum class VehicleKind { kMev, kHdv };

// IV.A: an MEV cooperates (DVP: broadcasts planned and desired trajectories and avoids
// others') or not: a non-cooperative MEV runs the same MPC and cost, but perceives every
// other vehicle as an HDV (II.F, from its state sensed one step earlier), broadcasts
// nothing, and its planned and desired trajectories are one; the others see it as an HDV.
enum class Mode { kCooperative, kNonCooperative };

struct VehicleSpec {
  std::string id;
  VehicleKind kind = VehicleKind::kMev;
  double length_m = 4.0;
  double width_m = 1.8;
  Mode mode = Mode::kCooperative;  // MEVs only
  friend bool operator==(const VehicleSpec&, const VehicleSpec&) = default;
  bool cooperating() const { return kind == VehicleKind::kMev && mode == Mode::kCooperative; }
};

// Centre point, heading (rad from +x), speed along the heading, longitudinal
// acceleration and yaw rate.
struct VehicleState {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  double speed = 0.0;
  double accel = 0.0;
  double yaw_rate = 0.0;
  friend bool operator==(const VehicleState&, const VehicleState&) = default;
};

// The control outputs are rates of change (II.B.1): longitudinal jerk c_a (m/s^3) and
// lateral yaw acceleration c_s (rad/s^2).
struct Controls {
  double jerk = 0.0;
  double yaw_accel = 0.0;
  friend bool operator==(const Controls&, const Controls&) = default;
};

// Advances `s` by dt under constant controls (semi-implicit Euler: rates first, then
// the quantities they drive, so a held control acts within the same step).
inline VehicleState advance(VehicleState s, Controls c, double dt_s);

inline const char* to_string(VehicleKind k) { return k == VehicleKind::kMev ? "mev" : "hdv"; }
inline const char* to_string(Mode m) {
  return m == Mode::kCooperative ? "cooperative" : "non_cooperative";
}

// The names above back to values (scenario files and run records); nothing for others.
inline std::optional<VehicleKind> kind_named(std::string_view s) {
  if (s == "mev") return VehicleKind::kMev;
  if (s == "hdv") return VehicleKind::kHdv;
  return std::nullopt;
}
inline std::optional<Mode> mode_named(std::string_view s) {
  if (s == "cooperative") return Mode::kCooperative;
  if (s == "non_cooperative") return Mode::kNonCooperative;
  return std::nullopt;
}

}  // namespace dvp::record

#include "dvp/record/kinematics.inl"
