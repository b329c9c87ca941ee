#pragma once
// A run record as a CommonRoad 2020a scenario (`dvp export --format commonroad`, values
// in, text out), so CommonRoad's own tools can draw or check a run. What it holds:
//   - the road: one straight lanelet per lane (ids 1..lanes, lane 0 the rightmost) along
//     +x, from 20 m behind the rearmost position any vehicle reaches to 20 m beyond the
//     foremost, in the run's own frame (an imported scenario's rotation is not undone);
//   - every vehicle as a dynamic obstacle of type car, id 100 + its index in scenario
//     order, its rectangle, and its state at every step of the run (time step = the
//     run's dt_s): position, heading, speed, acceleration, yaw rate;
//   - the planning problem CommonRoad requires: the first MEV's initial state (the first
//     vehicle's when the run has no MEV), with the run's span as its goal time. That
//     vehicle is also a dynamic obstacle, so its motion is drawn: the file is for
//     CommonRoad's tools to draw or check, not for importing back.
// What it loses: vehicle ids and kinds (MEV or HDV), the planned and desired
// trajectories, collisions and costs (a collided vehicle simply stops), the weights.
#include <string>

#include "dvp/record/record.hpp"

namespace dvp::reports {

// `date` is the scenario's date attribute (YYYY-MM-DD). InputError for a run of a single
// step (a trajectory needs a state after the initial one).
std::string commonroad_xml(const record::RunRecord& run, const std::string& date);

}  // namespace dvp::reports
