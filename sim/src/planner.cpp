#include "planner.hpp"

namespace dvp::sim {
namespace {

TwiddleOptions twiddle_options(const PlannerSettings& s) { return {s.tolerance, s.grow, s.shrink, s.max_evaluations}; }

}  // namespace

Plan optimise(const cost::CostContext& context, std::span<const Controls> warm, std::span<const Controls> other_warm,
              const PlannerSettings& settings, PlannerScratch& scratch, int& evaluations) {
  cost::begin(context, scratch.cost);
  // Start from the cheaper of this mode's previous solution and the other mode's: when
  // the others have made way, the swerve this vehicle desired is what it now plans.
  evaluations += 2;
  if (cost::total(context, other_warm, scratch.cost) < cost::total(context, warm, scratch.cost)) {
    warm = other_warm;
  }
  const std::size_t blocks = warm.size();
  scratch.blocks.resize(blocks);
  scratch.x0.resize(2 * blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    scratch.x0[2 * b] = warm[b].jerk / settings.jerk_unit;
    scratch.x0[2 * b + 1] = warm[b].yaw_accel / settings.yaw_accel_unit;
  }
  auto cost = [&](std::span<const double> x) {
    for (std::size_t b = 0; b < blocks; ++b) {
      scratch.blocks[b] = {x[2 * b] * settings.jerk_unit, x[2 * b + 1] * settings.yaw_accel_unit};
    }
    return cost::total(context, scratch.blocks, scratch.cost);
  };
  Plan best;
  bool have = false;
  // II.B: first every steering step to the left (+yaw), then to the right; keep the
  // cheaper. Ties keep the left run, so the choice is deterministic.
  for (const double steer : {+1.0, -1.0}) {
    scratch.x.assign(scratch.x0.begin(), scratch.x0.end());
    scratch.steps.resize(2 * blocks);
    for (std::size_t b = 0; b < blocks; ++b) {
      scratch.steps[2 * b] = 1.0;
      scratch.steps[2 * b + 1] = steer;
    }
    const double c = twiddle_in_place(cost, scratch.x, scratch.steps, twiddle_options(settings), evaluations);
    if (!have || c < best.cost) {
      best.cost = c;
      best.controls.resize(blocks);
      for (std::size_t b = 0; b < blocks; ++b) {
        best.controls[b] = {scratch.x[2 * b] * settings.jerk_unit, scratch.x[2 * b + 1] * settings.yaw_accel_unit};
      }
      have = true;
    }
  }
  return best;
}

PlanResult plan_update(const PlanInput& in, const PlannerSettings& settings, PlannerScratch& scratch) {
  cost::CostContext context{in.state,   in.phase_s, in.spec.length_m,     in.spec.width_m,
                            in.prediction, in.road,  in.weights,          in.planned_opponents};
  PlanResult r;
  r.planned = optimise(context, in.warm_planned, in.warm_desired, settings, scratch, r.evaluations);
  if (in.desired_is_planned) {
    r.desired = r.planned;
    return r;
  }
  context.opponents = in.desired_opponents;
  r.desired = optimise(context, in.warm_desired, in.warm_planned, settings, scratch, r.evaluations);
  r.importance = cost::importance(r.desired.cost, r.planned.cost);
  return r;
}

}  // namespace dvp::sim
