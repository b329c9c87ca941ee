#pragma once
// The safe default as a check on the executed plan (an extension). The paper
// relies on braking being "the safe default behaviour, should cooperation fail" (II.A,
// Fig. 3), but only through the cost: the collision weights of eq. (2) make a side-swipe of
// another MEV (collision_mev) some ninety times cheaper than hitting an obstacle, so a
// plan that runs into another MEV's broadcast plan can be cheaper than braking, and two
// MEVs can keep such plans for a second until they meet
// (docs/results/safety.md#what-the-collisions-are). The check looks at what the plan
// predicts, not at what it costs.
#include <span>

#include "planner.hpp"

namespace dvp::sim {

// Whether `own` runs into any of `opponents` other than their desired trajectories (those
// are what another MEV would like to do, not what it will do): III.B's test, rectangles
// grown by `inflation_m`, at matched times, whatever the collision weights are. A first
// overlap with another MEV's planned trajectory whose centre is then behind this one's
// (along its heading) does not count: that MEV runs into this one and, hearing this plan
// a step later (II.E), is the one to brake.
bool runs_into_any(std::span<const TrajectoryPoint> own, double own_half_length_m,
                   double own_half_width_m, std::span<const cost::Opponent> opponents,
                   double inflation_m);

// Whether an HDV of `opponents` behind `end` (the last point of a plan), overlapping it
// across the road, closes in faster than it drives and would reach its rectangle within
// `behind_s` seconds at the speeds of that point (II.F's constant velocity).
bool faster_hdv_behind(const TrajectoryPoint& end, double own_half_length_m,
                       double own_half_width_m, std::span<const cost::Opponent> opponents,
                       double behind_s);

// Into scratch.checked: the trajectory of `plan` for its first `ahead` prediction points,
// then braking straight (brake_straight at `decel`) from the state it has reached, on
// the plan's time grid; `plan` itself when `ahead` is 0 (or not below the points).
void brake_after(const cost::CostContext& context, std::span<const Controls> plan, int ahead,
                 double decel, PlannerScratch& scratch);

// A plan is unsafe when its trajectory runs into something (runs_into_any, the
// rectangles as scored, not inflated) or, with `ahead` > 0, when braking
// straight at max_decel after its first `ahead` points would (the safe default is no
// longer there once that much of the plan has been driven). When `planned` is unsafe and
// braking straight now (brake_straight) at max_decel / 4, / 2, 3/4 or all of it is not,
// replaces it by the cheapest of those that is safe and returns true; otherwise leaves it
// and returns false. With `behind_s` > 0 a plan is unsafe also when faster_hdv_behind
// its last point.
bool apply_safe_default(const cost::CostContext& context, double max_decel, int ahead,
                        double behind_s, PlannerScratch& scratch, Plan& planned, int& evaluations);

}  // namespace dvp::sim
