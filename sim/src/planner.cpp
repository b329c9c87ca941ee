#include "planner.hpp"

namespace dvp::sim {
namespace {

TwiddleOptions twiddle_options(const PlannerSettings& s) { return {s.tolerance, s.grow, s.shrink, s.max_evaluations}; }

}  // namespace

Plan optimise(const cost::CostContext& context, std::span<const Controls> warm, std::span<const Controls> other_warm,
              const PlannerSettings& settings, PlannerScratch& scratch, int& evaluations) {
  // Start from the cheaper of this mode's previous solution and the other mode's: when
  // the others have made way, the swerve this vehicle desired is what it now plans.
  evaluations += 2;
  if (cost::total(context, other_warm, scratch.points) < cost::total(context, warm, scratch.points)) {
    warm = other_warm;
  }
  const std::size_t blocks = warm.size();
  scratch.blocks.resize(blocks);
  std::vector<double> x0(2 * blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    x0[2 * b] = warm[b].jerk / settings.jerk_unit;
    x0[2 * b + 1] = warm[b].yaw_accel / settings.yaw_accel_unit;
  }
  auto cost = [&](std::span<const double> x) {
    for (std::size_t b = 0; b < blocks; ++b) {
      scratch.blocks[b] = {x[2 * b] * settings.jerk_unit, x[2 * b + 1] * settings.yaw_accel_unit};
    }
    return cost::total(context, scratch.blocks, scratch.points);
  };
  Plan best;
  bool have = false;
  // II.B: first every steering step to the left (+yaw), then to the right; keep the
  // cheaper. Ties keep the left run, so the choice is deterministic.
  for (const double steer : {+1.0, -1.0}) {
    std::vector<double> steps(2 * blocks);
    for (std::size_t b = 0; b < blocks; ++b) {
      steps[2 * b] = 1.0;
      steps[2 * b + 1] = steer;
    }
    const TwiddleResult r = twiddle(cost, x0, steps, twiddle_options(settings));
    evaluations += r.evaluations;
    if (!have || r.cost < best.cost) {
      best.cost = r.cost;
      best.controls.resize(blocks);
      for (std::size_t b = 0; b < blocks; ++b) {
        best.controls[b] = {r.x[2 * b] * settings.jerk_unit, r.x[2 * b + 1] * settings.yaw_accel_unit};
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
