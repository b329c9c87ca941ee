#pragma once
// Hand-built run records for renderer tests (no simulator needed): Fig. 1-like, two
// MEVs approaching an obstacle, each with planned and desired points.
#include <string>

#include "dvp/record/record.hpp"

namespace dvp::render::testing {

inline record::VehicleRecord mev(const std::string& id, double x, double y, double heading = 0.0) {
  record::VehicleRecord v;
  v.spec = {id, record::VehicleKind::kMev, 4.0, 1.8};
  v.state.x = x;
  v.state.y = y;
  v.state.heading = heading;
  v.state.speed = 15.0;
  return v;
}

inline record::VehicleRecord hdv(const std::string& id, double x, double y, double speed) {
  record::VehicleRecord v;
  v.spec = {id, record::VehicleKind::kHdv, 4.0, 1.8};
  v.state.x = x;
  v.state.y = y;
  v.state.speed = speed;
  return v;
}

inline record::TrajectoryRecord straight(double x, double y, double dy_per_point, int n,
                                         double dx = 1.05) {
  record::TrajectoryRecord t;
  for (int i = 1; i <= n; ++i) t.points.push_back({x + dx * i, y + dy_per_point * i});
  t.cost = 1.0;
  return t;
}

// steps: number of steps; M1 at lane 0 swerving in its desired trajectory, M2 lane 1,
// obstacle O... named H1 22 m ahead of M1.
inline record::RunRecord two_mev_run(int steps = 4, int points = 23) {
  record::RunRecord run;
  run.scenario.name = "test_two_mevs";
  run.scenario.title = "Two MEVs";
  run.scenario.road.lanes = 3;
  run.scenario.road.lane_width_m = 2.5;
  run.scenario.prediction.points = points;
  for (int k = 0; k < steps; ++k) {
    record::StepRecord s;
    s.step = k;
    s.t_s = 0.04 * k;
    auto m1 = mev("M1", 0.6 * k, 1.25);
    m1.planned = straight(m1.state.x, 1.25, 0.0, points);
    m1.desired = straight(m1.state.x, 1.25, 0.05 * k, points);
    auto m2 = mev("M2", 0.6 * k, 3.75);
    m2.planned = straight(m2.state.x, 3.75, 0.02 * k, points);
    m2.desired = straight(m2.state.x, 3.75, 0.03 * k, points);
    s.vehicles = {m1, m2, hdv("H1", 22.0, 1.25, 0.0)};
    run.steps.push_back(s);
  }
  // What the simulator would have written: the resolved weights and the vehicles at t = 0.
  run.scenario.weights = record::default_weights();
  for (const auto& v : run.steps.front().vehicles)
    run.scenario.vehicles.push_back({v.spec, v.state});
  return run;
}

}  // namespace dvp::render::testing
