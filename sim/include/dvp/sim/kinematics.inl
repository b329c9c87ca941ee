#pragma once
#include <algorithm>
#include <cmath>

namespace dvp::sim {

inline VehicleState advance(VehicleState s, Controls c, double dt_s) {
  s.accel += c.jerk * dt_s;
  s.yaw_rate += c.yaw_accel * dt_s;
  s.speed += s.accel * dt_s;
  if (s.speed <= 0.0) {  // brakes hold at standstill: the model never reverses or turns on the spot
    s.speed = 0.0;
    s.accel = std::max(s.accel, 0.0);
    s.yaw_rate = 0.0;
  }
  s.heading += s.yaw_rate * dt_s;
  s.x += s.speed * std::cos(s.heading) * dt_s;
  s.y += s.speed * std::sin(s.heading) * dt_s;
  return s;
}

}  // namespace dvp::sim
