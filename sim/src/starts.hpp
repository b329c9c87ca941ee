#pragma once
// Where Twiddle starts (II.B). The paper starts it twice from one point, the steering hint
// to the left and then to the right. Warm-started from the previous step's solution
// (planner.hpp), one variable moved at a time, it stays in the basin it starts in: a
// vehicle braking for an obstacle keeps braking although a swerve behind a vehicle that
// has passed has become much cheaper, because a swerve moves several blocks' yaw
// accelerations together. These starts are whole manoeuvres, one per kind the road
// allows: braking straight, and braking while swerving into each adjacent lane. Each is
// one evaluation; Twiddle then runs from the cheapest.
#include <array>
#include <span>
#include <vector>

#include "cost/total.hpp"

namespace dvp::sim {

// Braking straight from `context.start`: the control blocks that reach `decel` m/s^2 and
// a zero yaw rate by the end of the current control period and then hold both (the
// kinematics stop at standstill).
void brake_straight(const cost::CostContext& context, double decel, std::vector<Controls>& out);

// brake_straight at `decel`, with yaw accelerations a * (+1, -1, -1, +1) on the first four
// blocks (+1 on the first two when the first is less than half a period): a turn out,
// straightening and back, a lane change under braking. `a` is chosen so
// the horizon's last point ends near `target_y` (two secant steps from a = 0 and 1; the
// response is nearly linear in `a`), within +-`most_yaw_accel`.
void brake_and_swerve(const cost::CostContext& context, double decel, double target_y,
                      double most_yaw_accel, std::vector<TrajectoryPoint>& points,
                      std::vector<Controls>& out);

// The manoeuvres above for the context's road: braking straight at half and all of the
// III.I braking limit, and at half of it into each adjacent lane (none past the road's
// edges). Into `out`, reusing its vectors.
struct Starts {
  std::vector<std::vector<Controls>> blocks;
  std::vector<double> steer;  // the steering hint each is twiddled with: +1 left, -1 right
  std::size_t size = 0;
};
void manoeuvre_starts(const cost::CostContext& context, std::vector<TrajectoryPoint>& points,
                      Starts& out);

}  // namespace dvp::sim
