#include "optimality_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "twiddle.hpp"

namespace dvp::bench {

using record::Controls;
namespace cost = sim::cost;

PlanningState::PlanningState(const sim::PlanInput& in)
    : warm_planned_(in.warm_planned.begin(), in.warm_planned.end()),
      warm_desired_(in.warm_desired.begin(), in.warm_desired.end()),
      first_planned_(in.first_planned.begin(), in.first_planned.end()),
      first_desired_(in.first_desired.begin(), in.first_desired.end()),
      input_(in) {
  // Every track the opponents point at, once each, then the opponents pointing at the
  // copies (tracks_ is complete before any pointer into it is taken).
  std::map<const sim::Track*, std::size_t> index;
  for (const auto* list : {&in.planned_opponents, &in.desired_opponents}) {
    for (const cost::Opponent& o : *list) {
      if (index.emplace(o.track, tracks_.size()).second) tracks_.push_back(*o.track);
    }
  }
  auto copy = [&](std::span<const cost::Opponent> from, std::vector<cost::Opponent>& to) {
    for (cost::Opponent o : from) {
      o.track = &tracks_[index.at(o.track)];
      to.push_back(o);
    }
  };
  copy(in.planned_opponents, planned_);
  copy(in.desired_opponents, desired_);
  if (in.previous_planned) previous_planned_ = *in.previous_planned;
  if (in.previous_desired) previous_desired_ = *in.previous_desired;
  if (in.cells) cells_ = *in.cells;
  input_.planned_opponents = planned_;
  input_.desired_opponents = desired_;
  input_.warm_planned = warm_planned_;
  input_.warm_desired = warm_desired_;
  input_.previous_planned = previous_planned_ ? &*previous_planned_ : nullptr;
  input_.previous_desired = previous_desired_ ? &*previous_desired_ : nullptr;
  input_.cells = cells_ ? &*cells_ : nullptr;
  input_.first_planned = first_planned_;
  input_.first_desired = first_desired_;
}

const char* to_string(PlanMode m) { return m == PlanMode::kPlanned ? "planned" : "desired"; }

const char* to_string(Origin o) {
  switch (o) {
    case Origin::kPlanner:
      return "planner";
    case Origin::kPlannerTwiddle:
      return "planner+twiddle";
    case Origin::kStructured:
      return "structured";
    case Origin::kStructuredTwiddle:
      return "structured+twiddle";
    case Origin::kRandom:
      return "random";
    case Origin::kRandomTwiddle:
      return "random+twiddle";
  }
  return "?";
}

cost::CostContext context_for(const sim::PlanInput& in, const record::PlannerSettings& settings,
                              PlanMode mode) {
  return sim::planning_context(in, settings, mode == PlanMode::kDesired);
}

ControlRange control_range(const cost::CostContext& context, std::span<const double> cover_jerk,
                           std::span<const double> cover_yaw) {
  const record::Prediction& p = context.prediction;
  const auto blocks = static_cast<std::size_t>(p.blocks_touched(context.phase_s));
  int in_first = 0;
  while (in_first < p.points && p.block_of(context.phase_s, in_first) == 0) ++in_first;
  // Block 0 is what is left of the current period: as much shorter, as much more reach.
  const double first_scale = p.block_s() / (std::max(in_first, 1) * p.dt_s);
  ControlRange r;
  for (std::size_t b = 0; b < blocks; ++b) {
    const double scale = b == 0 ? std::max(1.0, first_scale) : 1.0;
    r.jerk.push_back(
        std::max(kJerkFloorUnits * scale, b < cover_jerk.size() ? cover_jerk[b] : 0.0));
    r.yaw.push_back(std::max(kYawFloorUnits * scale, b < cover_yaw.size() ? cover_yaw[b] : 0.0));
  }
  return r;
}

void random_controls(dvp::SplitMix64& rng, const ControlRange& range,
                     const record::PlannerSettings& settings, std::vector<Controls>& out) {
  out.resize(range.jerk.size());
  for (std::size_t b = 0; b < out.size(); ++b) {
    const double j = (2.0 * rng.unit() - 1.0) * range.jerk[b];
    const double y = (2.0 * rng.unit() - 1.0) * range.yaw[b];
    out[b] = {j * settings.jerk_unit, y * settings.yaw_accel_unit};
  }
}

void brake_and_swerve(const cost::CostContext& context, double decel, std::span<const double> shape,
                      double amplitude, std::vector<Controls>& out) {
  sim::brake_straight(context, decel, out);
  for (std::size_t b = 0; b < out.size() && b < shape.size(); ++b)
    out[b].yaw_accel += amplitude * shape[b];
}

double swerve_amplitude(const cost::CostContext& context, double decel,
                        std::span<const double> shape, double target_y, double most) {
  std::vector<Controls> blocks;
  std::vector<sim::TrajectoryPoint> points;
  const double sign = target_y >= context.start.y ? 1.0 : -1.0;
  // How far past the target the last point is (> 0: past it), with amplitude sign * a.
  auto past = [&](double a) {
    brake_and_swerve(context, decel, shape, sign * a, blocks);
    sim::predict(context.start, blocks, context.prediction, context.phase_s, points);
    return points.empty() ? 0.0 : sign * (points.back().state.y - target_y);
  };
  if (past(0.0) >= 0.0) return 0.0;
  if (past(most) <= 0.0) return sign * most;
  double lo = 0.0, hi = most;
  for (int k = 0; k < 50; ++k) {
    const double mid = (lo + hi) / 2;
    (past(mid) < 0.0 ? lo : hi) = mid;
  }
  return sign * (lo + hi) / 2;
}

std::vector<std::vector<Controls>> structured_candidates(const cost::CostContext& context) {
  const auto blocks = static_cast<std::size_t>(context.prediction.blocks_touched(context.phase_s));
  std::vector<std::vector<Controls>> out;
  out.emplace_back(blocks);  // hold the current acceleration and yaw rate
  std::vector<Controls> c;
  for (const double d : kBrakeDecels) {
    sim::brake_straight(context, d, c);
    out.push_back(c);
  }
  // Swerve and straighten; swerve and hold the new heading; swerve, counter and settle.
  static const std::vector<std::vector<double>> kShapes = {
      {1, -1, -1, 1}, {1, -1, 0, 0}, {1, -2, 1, 0}};
  constexpr double kMostYawAccel = 4.0;  // rad/s^2
  const record::Road& road = context.road;
  const int lane = road.lane_at(context.start.y);
  for (const int target : {lane - 1, lane + 1}) {
    if (target < 0 || target >= road.lanes) continue;
    for (const auto& shape : kShapes) {
      for (const double d : kSwerveDecels) {
        const double a =
            swerve_amplitude(context, d, shape, road.lane_centre_m(target), kMostYawAccel);
        for (const double s : kSwerveScales) {
          brake_and_swerve(context, d, shape, a * s, c);
          out.push_back(c);
        }
      }
    }
  }
  return out;
}

double twiddle_from(const cost::CostContext& context, const record::PlannerSettings& settings,
                    std::span<const Controls> start, double steer, cost::CostScratch& scratch,
                    std::vector<Controls>& out, long& evaluations) {
  const std::size_t blocks = start.size();
  std::vector<double> x(2 * blocks), step(2 * blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    x[2 * b] = start[b].jerk / settings.jerk_unit;
    x[2 * b + 1] = start[b].yaw_accel / settings.yaw_accel_unit;
    step[2 * b] = 1.0;
    step[2 * b + 1] = steer;
  }
  out.resize(blocks);
  auto cost = [&](std::span<const double> v, double bound) {
    for (std::size_t b = 0; b < blocks; ++b) {
      out[b] = {v[2 * b] * settings.jerk_unit, v[2 * b + 1] * settings.yaw_accel_unit};
    }
    return cost::total(context, out, scratch, bound);
  };
  const sim::TwiddleOptions options{settings.tolerance, settings.grow, settings.shrink,
                                    settings.max_evaluations};
  cost::begin(context, scratch);
  int made = 0;
  const double c = sim::twiddle_in_place(cost, x, step, options, made);
  evaluations += made;
  for (std::size_t b = 0; b < blocks; ++b) {
    out[b] = {x[2 * b] * settings.jerk_unit, x[2 * b + 1] * settings.yaw_accel_unit};
  }
  return c;
}

namespace {

struct Candidate {
  double cost = 0.0;
  std::vector<Controls> controls;
};
bool cheaper(const Candidate& a, const Candidate& b) { return a.cost < b.cost; }

}  // namespace

SearchResult reference_search(const cost::CostContext& context,
                              const record::PlannerSettings& settings,
                              std::span<const Controls> planner_answer,
                              std::span<const std::vector<Controls>> extra_starts,
                              const ControlRange& range, const SearchOptions& options,
                              cost::CostScratch& scratch) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SearchResult r;
  auto evaluate = [&](std::span<const Controls> blocks, double bound) {
    ++r.evaluations;
    return cost::total(context, blocks, scratch, bound);
  };
  auto consider = [&](double c, std::span<const Controls> blocks, Origin origin) {
    if (!(c < r.cost)) return;
    r.cost = c;
    r.controls.assign(blocks.begin(), blocks.end());
    r.origin = origin;
  };
  cost::begin(context, scratch);
  r.planner_cost = evaluate(planner_answer, kInf);
  r.cost = r.planner_cost;
  r.controls.assign(planner_answer.begin(), planner_answer.end());
  r.origin = Origin::kPlanner;

  // Structured candidates (and the extra starts of the planner's own blocks count).
  std::vector<Candidate> structured;
  for (auto& c : structured_candidates(context)) structured.push_back({0.0, std::move(c)});
  for (const auto& e : extra_starts) {
    if (e.size() == planner_answer.size()) structured.push_back({0.0, e});
  }
  for (Candidate& c : structured) {
    c.cost = evaluate(c.controls, kInf);
    consider(c.cost, c.controls, Origin::kStructured);
  }
  std::stable_sort(structured.begin(), structured.end(), cheaper);
  structured.resize(std::min<std::size_t>(structured.size(),
                                          static_cast<std::size_t>(options.structured_restarts)));

  // Uniform draws: the best `keep` kept in a max-heap, the worst of them on top, and the
  // best of each run of options.chunk draws (starts spread over the draws, not only the
  // few best, which may lie in one basin). A draw is summed only until it reaches the
  // larger of the heap's top and its chunk's best so far (cost::total's bound): below
  // it, every cost compared is a true one.
  const auto keep = static_cast<std::size_t>(std::max(options.random_restarts, 1));
  const long chunk = std::max<long>(options.chunk, 1);
  std::vector<Candidate> best, chunk_best;
  Candidate in_chunk{kInf, {}};
  dvp::SplitMix64 rng(options.key);
  std::vector<Controls> draw;
  for (long i = 0; i < options.random; ++i) {
    random_controls(rng, range, settings, draw);
    const double top = best.size() == keep ? best.front().cost : kInf;
    const double bound = std::max(top, in_chunk.cost);
    const double c = evaluate(draw, bound);
    if (c < in_chunk.cost) in_chunk = {c, draw};
    if ((i + 1) % chunk == 0 || i + 1 == options.random) {
      chunk_best.push_back(std::move(in_chunk));
      in_chunk = {kInf, {}};
    }
    if (!(c < top)) continue;
    if (best.size() == keep) {
      std::pop_heap(best.begin(), best.end(), cheaper);
      best.back() = {c, draw};
    } else {
      best.push_back({c, draw});
    }
    std::push_heap(best.begin(), best.end(), cheaper);
  }
  std::sort_heap(best.begin(), best.end(), cheaper);
  r.best_random = best.empty() ? kInf : best.front().cost;
  if (!best.empty()) consider(best.front().cost, best.front().controls, Origin::kRandom);
  best.resize(std::min<std::size_t>(
      best.size(), static_cast<std::size_t>(std::max(options.random_restarts, 0))));
  // A chunk's best that is among the best already is not started twice.
  for (Candidate& c : chunk_best) {
    const bool known = std::any_of(best.begin(), best.end(), [&](const Candidate& b) {
      return b.cost == c.cost && b.controls == c.controls;
    });
    if (!known && c.cost < kInf) best.push_back(std::move(c));
  }

  // Twiddle, both steering hints, from each.
  std::vector<Controls> out;
  for (const double steer : {+1.0, -1.0}) {
    for (const Candidate& c : best)
      consider(twiddle_from(context, settings, c.controls, steer, scratch, out, r.evaluations), out,
               Origin::kRandomTwiddle);
    for (const Candidate& c : structured)
      consider(twiddle_from(context, settings, c.controls, steer, scratch, out, r.evaluations), out,
               Origin::kStructuredTwiddle);
  }
  r.planner_twiddled = kInf;
  for (const double steer : {+1.0, -1.0}) {
    const double c =
        twiddle_from(context, settings, planner_answer, steer, scratch, out, r.evaluations);
    r.planner_twiddled = std::min(r.planner_twiddled, c);
    consider(c, out, Origin::kPlannerTwiddle);
  }
  // The reference's cost once more from scratch, with no bound: a true cost.
  cost::begin(context, scratch);
  r.cost = evaluate(r.controls, kInf);
  return r;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double at = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace dvp::bench
