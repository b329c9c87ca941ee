#pragma once
#include <algorithm>
#include <cmath>

namespace dvp::record {

// advance() in two parts, so a caller that already knows cos and sin of the new heading
// (the planner's prediction, when a candidate's heading is the previous one's) need not
// compute them again; the arithmetic is the same either way.
// The rates, speed and heading.
inline VehicleState advance_heading(VehicleState s, Controls c, double dt_s) {
  s.accel += c.jerk * dt_s;
  s.yaw_rate += c.yaw_accel * dt_s;
  s.speed += s.accel * dt_s;
  if (s.speed <= 0.0) {  // brakes hold at standstill: the model never reverses or turns on the spot
    s.speed = 0.0;
    s.accel = std::max(s.accel, 0.0);
    s.yaw_rate = 0.0;
  }
  s.heading += s.yaw_rate * dt_s;
  return s;
}
// The position, along the new heading (cos_h, sin_h of s.heading).
inline void advance_position(VehicleState& s, double cos_h, double sin_h, double dt_s) {
  s.x += s.speed * cos_h * dt_s;
  s.y += s.speed * sin_h * dt_s;
}

inline VehicleState advance(VehicleState s, Controls c, double dt_s) {
  s = advance_heading(s, c, dt_s);
  advance_position(s, std::cos(s.heading), std::sin(s.heading), dt_s);
  return s;
}

}  // namespace dvp::record
