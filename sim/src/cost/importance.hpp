#pragma once
// III.C, eq. (3): the importance a vehicle gives its desired trajectory.
namespace dvp::sim::cost {

// K = 1 - C(desired) / C(planned), clamped to [0, 1] (0 when the planned cost is not
// positive).
double importance(double desired_cost, double planned_cost);

}  // namespace dvp::sim::cost
