#pragma once
// Builders for hand-computed cost cases.
#include <vector>

#include "trajectory.hpp"

namespace dvp::sim::test {

// A point at (x, y) moving at `speed` along `heading`.
inline TrajectoryPoint at(double x, double y, double speed = 0.0, double heading = 0.0) {
  TrajectoryPoint p;
  p.state = {x, y, heading, speed, 0.0, 0.0};
  p.cos_h = std::cos(heading);
  p.sin_h = std::sin(heading);
  return p;
}

inline Track track_of(std::vector<VehicleState> states, double length = 4.0, double width = 1.8) {
  Track t;
  for (const auto& s : states) t.points.push_back(track_point(s));
  t.half_length_m = length / 2;
  t.half_width_m = width / 2;
  return t;
}

// A 4 x 1.8 m HDV's forecast (II.F) from `sensed`, 0.04 s old, on the default grid.
inline Track hdv_at(const VehicleState& sensed) {
  Track t;
  predict_hdv(sensed, 0.04, Prediction{}, t);
  t.half_length_m = 2.0;
  t.half_width_m = 0.9;
  return t;
}

}  // namespace dvp::sim::test
