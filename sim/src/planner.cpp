#include "planner.hpp"

#include <limits>

#include "dvp/base/splitmix.hpp"
#include "safe_default.hpp"
#include "starts.hpp"

namespace dvp::sim {
namespace {

TwiddleOptions twiddle_options(const PlannerSettings& s) {
  return {s.tolerance, s.grow, s.shrink, s.max_evaluations};
}

// cost::total, or the cost this optimisation already summed for the same blocks where it
// decides the same (CostMemo).
double summed(const cost::CostContext& context, std::span<const Controls> blocks,
              PlannerScratch& scratch, double bound = std::numeric_limits<double>::infinity()) {
  const CostMemo::Found found = scratch.memo.find(blocks, bound);
  if (found.cost) return *found.cost;
  const double c = cost::total(context, blocks, scratch.cost, bound);
  scratch.memo.keep(found, blocks, c, bound);
  return c;
}

}  // namespace

Plan optimise(const cost::CostContext& context, std::span<const Controls> warm,
              std::span<const Controls> other_warm, const PlannerSettings& settings,
              std::uint64_t noise_key, PlannerScratch& scratch, int& evaluations) {
  cost::begin(context, scratch.cost);
  scratch.memo.clear();
  // Start from the cheaper of this mode's previous solution and the other mode's: when
  // the others have made way, the swerve this vehicle desired is what it now plans.
  evaluations += 2;
  if (summed(context, other_warm, scratch) < summed(context, warm, scratch)) {
    warm = other_warm;
  }
  // IV.C.2: two vehicles in mirror-image situations otherwise make the same choice at the
  // same step; a small random move of the start lets one of them win.
  if (settings.noise > 0.0) {
    add_noise(warm, settings, noise_key, scratch.noisy);
    warm = scratch.noisy;
  }
  const std::size_t blocks = warm.size();
  scratch.blocks.resize(blocks);
  auto cost = [&](std::span<const double> x, double bound) {
    for (std::size_t b = 0; b < blocks; ++b) {
      scratch.blocks[b] = {x[2 * b] * settings.jerk_unit, x[2 * b + 1] * settings.yaw_accel_unit};
    }
    return summed(context, scratch.blocks, scratch, bound);
  };
  Plan best;
  bool have = false;
  auto twiddle_from = [&](std::span<const Controls> start, double steer) {
    scratch.x.resize(2 * blocks);
    scratch.steps.resize(2 * blocks);
    for (std::size_t b = 0; b < blocks; ++b) {
      scratch.x[2 * b] = start[b].jerk / settings.jerk_unit;
      scratch.x[2 * b + 1] = start[b].yaw_accel / settings.yaw_accel_unit;
      scratch.steps[2 * b] = 1.0;
      scratch.steps[2 * b + 1] = steer;
    }
    const double c =
        twiddle_in_place(cost, scratch.x, scratch.steps, twiddle_options(settings), evaluations);
    if (have && !(c < best.cost)) return;
    best.cost = c;
    best.controls.resize(blocks);
    for (std::size_t b = 0; b < blocks; ++b) {
      best.controls[b] = {scratch.x[2 * b] * settings.jerk_unit,
                          scratch.x[2 * b + 1] * settings.yaw_accel_unit};
    }
    have = true;
  };
  // II.B: first every steering step to the left (+yaw), then to the right; keep the
  // cheaper. Ties keep the earlier run, so the choice is deterministic.
  twiddle_from(warm, +1.0);
  twiddle_from(warm, -1.0);
  // The brake start (an extension): Twiddle moves one control at a time, so from a warm start
  // that runs into something it can settle on a cheaper crash rather than find braking,
  // which changes the first block a lot. When braking straight is cheaper than what the
  // two runs found, a third run starts there; otherwise it costs one evaluation.
  if (settings.brake_start_decel > 0.0) {
    brake_straight(context, settings.brake_start_decel, scratch.brake);
    ++evaluations;
    if (summed(context, scratch.brake, scratch) < best.cost) twiddle_from(scratch.brake, +1.0);
  }
  // An extension of II.B (starts.hpp): the warm start holds Twiddle in its basin, so a
  // third run starts from the cheapest whole manoeuvre the road allows, when that is
  // cheaper than what the two runs found.
  if (settings.manoeuvre_starts) {
    manoeuvre_starts(context, scratch.points, scratch.starts);
    std::size_t cheapest = 0;
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < scratch.starts.size; ++k) {
      ++evaluations;
      const double c = summed(context, scratch.starts.blocks[k], scratch);
      if (c < least) least = c, cheapest = k;
    }
    if (least < best.cost)
      twiddle_from(scratch.starts.blocks[cheapest], scratch.starts.steer[cheapest]);
  }
  return best;
}

void add_noise(std::span<const Controls> start, const PlannerSettings& settings, std::uint64_t key,
               std::vector<Controls>& out) {
  out.assign(start.begin(), start.end());
  auto draw = [&](std::size_t b, std::uint64_t variable) {
    return settings.noise * (2.0 * keyed_unit(key, {b, variable}) - 1.0);
  };
  for (std::size_t b = 0; b < out.size(); ++b) {
    out[b].jerk += draw(b, 0) * settings.jerk_unit;
    out[b].yaw_accel += draw(b, 1) * settings.yaw_accel_unit;
  }
}

cost::CostContext planning_context(const PlanInput& in, const PlannerSettings& settings,
                                   bool desired) {
  cost::CostContext context{in.state,      in.phase_s, in.spec.length_m, in.spec.width_m,
                            in.prediction, in.road,    in.weights,       in.planned_opponents};
  context.cruise_mps = in.cruise_mps;
  context.stickiness = settings.stickiness;
  context.previous = in.previous_planned;
  context.cells = in.cells;
  context.first = in.first_planned;
  if (desired) {
    context.opponents = in.desired_opponents;
    context.previous = in.previous_desired;
    context.first = in.first_desired;
  }
  return context;
}

PlanResult plan_update(const PlanInput& in, const PlannerSettings& settings,
                       PlannerScratch& scratch) {
  cost::CostContext context = planning_context(in, settings, false);
  // The two modes' noise differs (the key's last fold), so neither copies the other's.
  const std::uint64_t planned_key = mix64(in.noise_key + 1), desired_key = mix64(in.noise_key + 2);
  PlanResult r;
  r.planned = optimise(context, in.warm_planned, in.warm_desired, settings, planned_key, scratch,
                       r.evaluations);
  // Only the planned trajectory is executed, so only it falls back to the safe default.
  if (settings.safe_default_decel > 0.0) {
    apply_safe_default(context, settings.safe_default_decel, settings.safe_default_ahead,
                       settings.safe_default_behind_s, scratch, r.planned, r.evaluations);
  }
  if (in.desired_is_planned) {
    r.desired = r.planned;
    return r;
  }
  context = planning_context(in, settings, true);
  r.desired = optimise(context, in.warm_desired, in.warm_planned, settings, desired_key, scratch,
                       r.evaluations);
  r.importance = cost::importance(r.desired.cost, r.planned.cost);
  return r;
}

}  // namespace dvp::sim
