#include "safe_default.hpp"

#include <algorithm>
#include <cmath>

namespace dvp::sim {

bool runs_into_any(std::span<const TrajectoryPoint> own, double own_half_length_m,
                   double own_half_width_m, std::span<const cost::Opponent> opponents,
                   double inflation_m) {
  for (const cost::Opponent& o : opponents) {
    if (o.source == cost::Opponent::Source::kDesired) continue;
    // Weight 1 only switches the rectangle test on; no cost is formed.
    const cost::PairGeometry g = cost::pair_geometry({}, own_half_length_m, own_half_width_m,
                                                     *o.track, inflation_m, 0.0, 1.0);
    int hit = -1;
    cost::pair_terms(own, *o.track, g, 0, {}, {}, hit);
    if (hit < 0) continue;
    // Another MEV that runs into this one from behind is the one to brake: it hears this
    // plan one step later (II.E). An HDV does not (II.F), so it counts.
    const TrajectoryPoint& a = own[static_cast<std::size_t>(hit)];
    const TrackPoint& b = o.track->points[static_cast<std::size_t>(hit)];
    if (o.source == cost::Opponent::Source::kPlanned &&
        (b.x - a.state.x) * a.cos_h + (b.y - a.state.y) * a.sin_h < 0.0)
      continue;
    return true;
  }
  return false;
}

bool faster_hdv_behind(const TrajectoryPoint& end, double own_half_length_m,
                       double own_half_width_m, std::span<const cost::Opponent> opponents,
                       double behind_s) {
  const double own_vx = end.state.speed * end.cos_h;
  for (const cost::Opponent& o : opponents) {
    if (o.source != cost::Opponent::Source::kHdv || o.track->points.empty()) continue;
    const TrackPoint& b = o.track->points.back();
    if (std::abs(b.y - end.state.y) >= own_half_width_m + o.track->half_width_m) continue;
    const double gap = (end.state.x - b.x) - (own_half_length_m + o.track->half_length_m);
    const double closing = b.vx - own_vx;
    if (gap >= 0.0 && closing > 0.0 && gap < closing * behind_s) return true;
  }
  return false;
}

void brake_after(const cost::CostContext& context, std::span<const Controls> plan, int ahead,
                 double decel, PlannerScratch& scratch) {
  const Prediction& p = context.prediction;
  predict(context.start, plan, p, context.phase_s, scratch.checked);
  if (ahead <= 0 || ahead >= p.points) return;
  cost::CostContext tail = context;
  tail.start = scratch.checked[static_cast<std::size_t>(ahead - 1)].state;
  // The braking's own current period: the phase the plan has reached, counted on the
  // clock's periods as Simulation::prepare() counts them.
  const double phase = context.phase_s + ahead * p.dt_s;
  tail.phase_s = std::max(0.0, phase - static_cast<double>(p.period_of(phase)) * p.block_s());
  tail.prediction.points = p.points - ahead;
  brake_straight(tail, decel, scratch.brake_tail);
  predict(tail.start, scratch.brake_tail, tail.prediction, tail.phase_s, scratch.tail);
  std::copy(scratch.tail.begin(), scratch.tail.end(), scratch.checked.begin() + ahead);
}

bool apply_safe_default(const cost::CostContext& context, double max_decel, int ahead,
                        double behind_s, PlannerScratch& scratch, Plan& planned, int& evaluations) {
  // The rectangles as scored (III.B: the tolerance is for planning, not for judging an
  // outcome): with it, a pass the planner keeps a hair wider than the tolerance, as in
  // Fig. 1's cooperative swerve, would count as a collision.
  const double hl = context.length_m / 2, hw = context.width_m / 2, inflation = 0.0;
  auto unsafe = [&](std::span<const Controls> blocks) {
    brake_after(context, blocks, 0, max_decel, scratch);
    if (runs_into_any(scratch.checked, hl, hw, context.opponents, inflation)) return true;
    if (behind_s > 0.0 && !scratch.checked.empty() &&
        faster_hdv_behind(scratch.checked.back(), hl, hw, context.opponents, behind_s))
      return true;
    if (ahead <= 0) return false;
    brake_after(context, blocks, ahead, max_decel, scratch);
    return runs_into_any(scratch.checked, hl, hw, context.opponents, inflation);
  };
  if (!unsafe(planned.controls)) return false;
  cost::begin(context, scratch.cost);
  bool found = false;
  for (int quarter = 1; quarter <= 4; ++quarter) {
    brake_straight(context, max_decel * quarter / 4.0, scratch.brake);
    if (unsafe(scratch.brake)) continue;
    ++evaluations;
    const double c = cost::total(context, scratch.brake, scratch.cost);
    // The first safe braking is taken whatever it costs; a harder one only when cheaper.
    if (found && !(c < planned.cost)) continue;
    planned.controls = scratch.brake;
    planned.cost = c;
    found = true;
  }
  return found;
}

}  // namespace dvp::sim
