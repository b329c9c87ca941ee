#pragma once
// The optimiser's settings (II.B): how Twiddle steps through the control changes and
// when it stops. They change every plan, so they are parameters of a run like the
// weights: defaults in scenarios/weights.toml's [planner] table, overridable per
// scenario, written into run.json; each is declared with its key and range in
// parameter_registry.hpp.

namespace dvp::record {

struct PlannerSettings {
  // II.D control changes are optimised in these units, so one tolerance fits both.
  double jerk_unit = 0.0;       // m/s^3 per optimiser unit
  double yaw_accel_unit = 0.0;  // rad/s^2 per optimiser unit
  // II.B Twiddle (ref. [9]).
  double tolerance = 0.0;   // converged when the sum of |step| falls below this (optimiser units)
  double grow = 0.0;        // factor on a step that improved the cost
  double shrink = 0.0;      // factor on a step that did not (its sign flips too)
  int max_evaluations = 0;  // per Twiddle run; a hard stop whose result is still used
  // A third Twiddle run from braking straight (an extension of II.B): the
  // deceleration it reaches by the end of the current control period, m/s^2; 0 = off
  // (the paper's two runs only).
  double brake_start_decel = 0.0;
  // A third Twiddle run from the cheapest whole manoeuvre (braking straight, braking into
  // each adjacent lane; sim/src/starts.hpp), when it is cheaper than the two runs' result:
  // an extension of II.B; 0 = off (the paper's two runs only).
  int manoeuvre_starts = 0;
  // The safe default (II.A, Fig. 3: "the default behaviour is the safe behaviour, should
  // cooperation fail"), as a check on the executed plan (an extension): when the
  // planned trajectory runs into an HDV's forecast or another MEV's broadcast planned
  // trajectory (III.B's rectangles, as scored) and braking straight at some deceleration up
  // to this one (m/s^2) runs into none of them, the vehicle plans, broadcasts and
  // executes that braking instead; 0 = off.
  double safe_default_decel = 0.0;
  // With the safe default on, a plan also falls back to it when braking straight at
  // safe_default_decel after the plan's first `safe_default_ahead` prediction points would
  // run into something (the plan gives up the safe default); 0 = only its own trajectory
  // is checked.
  int safe_default_ahead = 0;
  // With the safe default on, a plan also falls back to it when at its end an HDV behind
  // it, across the road within both half widths, closes in on it faster than it drives
  // and would reach it within this many seconds at the speeds of the plan's last point
  // (II.F's constant velocity): an HDV does not react, so a lane change ahead of a faster
  // one is unsafe even when the contact lies beyond the horizon; 0 = off.
  double safe_default_behind_s = 0.0;
  // The remedies IV.C.2 proposes for the symmetric race, all 0 = off:
  // noise: each Twiddle start is perturbed by a uniform draw in [-noise, +noise]
  //   optimiser units per variable, seeded by the scenario's seed, the step and the vehicle;
  // stickiness: weight on the squared distance (m^2) from the trajectory of the same mode
  //   this vehicle itself planned at the previous step, time-aligned (cost/stickiness.cpp);
  // lane_priority: p in cost::lane_priority_factor, the weight a receiver gives another
  //   MEV's trajectories by their lanes (lane 0, the legal "slow" lane, gives way).
  double noise = 0.0;
  double stickiness = 0.0;
  double lane_priority = 0.0;
  friend bool operator==(const PlannerSettings&, const PlannerSettings&) = default;
};

}  // namespace dvp::record
