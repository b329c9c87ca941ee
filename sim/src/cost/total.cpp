#include "total.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <utility>

namespace dvp::sim::cost {
namespace {

// Culling keeps this much more than the exact reach, far above any rounding of the
// distances it is compared with (positions are within 1e5 m).
constexpr double kMarginM = 1e-3;

// The first point whose control block differs (bit for bit) from the last candidate's.
std::size_t first_changed_point(std::span<const Controls> blocks, const CostScratch& s) {
  const std::size_t n = s.point_block.size();
  if (s.blocks.size() != blocks.size() || s.points.size() != n) return 0;
  std::size_t b = 0;
  while (b < blocks.size() && std::memcmp(&blocks[b], &s.blocks[b], sizeof(Controls)) == 0) ++b;
  const int last = static_cast<int>(blocks.size()) - 1;
  std::size_t i = 0;
  while (i < n && static_cast<std::size_t>(std::min(s.point_block[i], last)) < b) ++i;
  return i;
}

// How many leading points of the current candidate an opponent's sums still hold.
std::size_t kept_points(const CostScratch& s, std::size_t q) {
  // Looking further back than this costs more than summing again.
  constexpr std::uint64_t kLookBack = 32;
  const std::uint64_t k = s.stamp[q];
  if (k <= s.first_candidate || s.candidate - k > kLookBack) return 0;
  const auto at = [&](std::uint64_t j) { return s.changed_from[j - s.first_candidate - 1]; };
  std::uint32_t kept = at(s.candidate);
  for (std::uint64_t j = k + 1; j < s.candidate; ++j) kept = std::min(kept, at(j));
  return kept;
}

bool culled(const Bounds& own, const Bounds& other, double rx, double ry) {
  return other.x_min - own.x_max > rx || own.x_min - other.x_max > rx ||
         other.y_min - own.y_max > ry || own.y_min - other.y_max > ry;
}

// Culled run by run: no point is within reach of the other's at the same time.
bool culled(const RunBounds& own, const RunBounds& other, double rx, double ry) {
  for (std::size_t k = 0; k < kRuns; ++k) {
    if (!culled(own[k], other[k], rx, ry)) return false;
  }
  return true;
}

// Opponent q's pair geometry and culling distances, once per optimisation.
void prepare_opponent(const CostContext& c, CostScratch& s, std::size_t q) {
  if (s.prepared[q] == s.generation) return;
  s.prepared[q] = s.generation;
  const Weights& w = c.weights;
  const Opponent& op = c.opponents[q];
  const OverlapThresholds t{w.overlap_epsilon_m, w.overlap_max_distance_m, w.overlap_max_lateral_m};
  const PairGeometry g =
      pair_geometry(t, c.length_m / 2, c.width_m / 2, *op.track, w.collision_tolerance_m,
                    op.overlap_weight, op.collision_weight);
  s.geometry[q] = g;
  // III.A counts a point only within max_distance and max_lateral; III.B's rectangles
  // overlap only within their bounding circles' reach.
  const double boxes = g.collision ? std::sqrt(g.circle_d2) : 0.0;
  const double ox = g.overlap ? t.max_distance_m : 0.0;
  const double oy = g.overlap ? std::min(t.max_lateral_m, t.max_distance_m) : 0.0;
  s.reach_x[q] = std::max(ox, boxes) + kMarginM;
  s.lateral_y[q] = oy;
  s.circle_y[q] = boxes;
  s.extent_y[q] = g.collision ? g.other_half_length_m * op.track->max_abs_sin +
                                    g.other_half_width_m * op.track->max_abs_cos
                              : 0.0;
}

bool inside(const Bounds& a, const Bounds& b) {
  return a.x_min >= b.x_min && a.x_max <= b.x_max && a.y_min >= b.y_min && a.y_max <= b.y_max;
}

// The opponents, in their order (the sum's), that a candidate whose points lie in `box`
// may have to sum: those not culled from a window around the box at their widest reach.
// Twiddle's candidates move little, so the list is kept until one leaves the window.
const std::vector<int>& near_opponents(const CostContext& c, const Bounds& box, CostScratch& s) {
  // How far the window reaches beyond the candidate that made it.
  constexpr double kSlackXM = 2.0, kSlackYM = 0.5;
  if (std::isfinite(box.x_min) && inside(box, s.window)) return s.near;
  s.near.clear();
  const std::size_t m = c.opponents.size();
  if (!std::isfinite(box.x_min)) {  // nothing can be culled against it
    s.window = Bounds{Bounds::kInf, -Bounds::kInf, Bounds::kInf, -Bounds::kInf};
    for (std::size_t q = 0; q < m; ++q) {
      prepare_opponent(c, s, q);
      s.near.push_back(static_cast<int>(q));
    }
    return s.near;
  }
  s.window = {box.x_min - kSlackXM, box.x_max + kSlackXM, box.y_min - kSlackYM,
              box.y_max + kSlackYM};
  auto consider = [&](std::size_t q) {
    prepare_opponent(c, s, q);
    // At its widest across the road: whatever the candidate's own extent.
    const double reach_y = std::max(s.lateral_y[q], s.circle_y[q]) + kMarginM;
    if (!culled(s.window, c.opponents[q].track->bounds, s.reach_x[q], reach_y))
      s.near.push_back(static_cast<int>(q));
  };
  // Entries ascend, and so do an actor's opponents: the list keeps the opponents' order.
  for_each_near(c.cells ? *c.cells : s.own_cells, s.window.x_min, s.window.x_max, s.max_reach_x,
                s.marks, [&](std::size_t e) {
                  if (!c.cells) return consider(e);
                  for (int q = c.first[e]; q < c.first[e + 1]; ++q)
                    consider(static_cast<std::size_t>(q));
                });
  return s.near;
}

}  // namespace

void begin(const CostContext& c, CostScratch& s) {
  const Weights& w = c.weights;
  const std::size_t n = static_cast<std::size_t>(c.prediction.points), m = c.opponents.size();
  s.blocks.clear();
  s.point_block.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    s.point_block[i] = c.prediction.block_of(c.phase_s, static_cast<int>(i));
  // Per-opponent state is sized up only and never cleared: what it holds is read only
  // once made for this optimisation (prepare_opponent, stamp), so begin() costs nothing per
  // opponent when the context brings its cells.
  auto at_least = [](auto& v, std::size_t size) {
    if (v.size() < size) v.resize(size);
  };
  at_least(s.own, n);
  at_least(s.pairs, n * m);
  for (auto* v : {&s.reach_x, &s.lateral_y, &s.circle_y, &s.extent_y}) at_least(*v, m);
  at_least(s.geometry, m);
  at_least(s.hits, m);
  at_least(s.severity, m);
  at_least(s.stamp, m);
  at_least(s.prepared, m);
  s.first_candidate = s.candidate;
  s.changed_from.clear();
  if (++s.generation == 0) {  // wrapped: nothing made before may pass for this optimisation's
    std::fill(s.prepared.begin(), s.prepared.end(), 0);
    s.generation = 1;
  }
  s.window = Bounds{Bounds::kInf, -Bounds::kInf, Bounds::kInf, -Bounds::kInf};  // empty: none yet
  s.lanes = lane_centres(c.road);
  s.own_half_length_m =
      c.length_m / 2 + w.collision_tolerance_m / 2;  // as pair_geometry grows them
  s.own_half_width_m = c.width_m / 2 + w.collision_tolerance_m / 2;
  if (!c.cells) {
    s.boxes.resize(m);
    s.own_cells.widest_half_length_m = s.own_cells.widest_half_width_m = 0.0;
    for (std::size_t o = 0; o < m; ++o) {
      const Track& t = *c.opponents[o].track;
      s.boxes[o] = t.bounds;
      s.own_cells.widest_half_length_m =
          std::max(s.own_cells.widest_half_length_m, t.half_length_m);
      s.own_cells.widest_half_width_m = std::max(s.own_cells.widest_half_width_m, t.half_width_m);
    }
    sort_into_cells(s.boxes, s.own_cells);
  }
  // At least every opponent's reach_x (prepare_opponent()): III.A's max distance, or the bounding
  // circles' reach, whose expression grows with the other's half sizes.
  const Cells& cells = c.cells ? *c.cells : s.own_cells;
  const double other_hl = cells.widest_half_length_m + w.collision_tolerance_m / 2;
  const double other_hw = cells.widest_half_width_m + w.collision_tolerance_m / 2;
  const double ra = s.own_half_length_m * s.own_half_length_m +
                    s.own_half_width_m * s.own_half_width_m,
               rb = other_hl * other_hl + other_hw * other_hw;
  s.max_reach_x =
      std::max(w.overlap_max_distance_m, std::sqrt(ra + rb + 2.0 * std::sqrt(ra * rb))) + kMarginM;
}

namespace {

// III.D-III.I and IV.C.2's stickiness over points from..n-1, on from the sums kept after
// point from - 1; returns their weighted sum.
double own_terms(const CostContext& c, CostScratch& s, std::span<const TrajectoryPoint> own,
                 std::size_t from) {
  const Weights& w = c.weights;
  OwnSums o;
  if (from == 0) {
    o.progress_prev_vx = c.start.speed * std::cos(c.start.heading);
  } else {
    o = s.own[from - 1];
  }
  const ConstraintLimits limits{w.max_forward_accel, w.max_braking_decel, w.min_speed,
                                w.max_yaw_rate};
  const double road_lo = c.road.y_min_m() + c.width_m / 2,
               road_hi = c.road.y_max_m() - c.width_m / 2;
  const Track* previous = c.stickiness > 0.0 ? c.previous : nullptr;
  for (std::size_t i = from; i < own.size(); ++i) {
    const TrajectoryPoint& p = own[i];
    add_long_jerk(o, p);
    add_forward_accel(o, p);
    add_lat_jerk(o, p);
    add_progress(o, p);
    add_speed_deficit(o, p, c.cruise_mps);
    add_lane_keeping(o, p, s.lanes);
    add_road_keeping(o, p, road_lo, road_hi);
    add_violation(o, p, limits);
    if (previous) add_stickiness(o, p, previous->points[i]);
    s.own[i] = o;
  }
  // Term by term in the order and with the expressions of each term's own function.
  double sum = w.long_jerk * o.long_jerk + w.forward_accel * o.forward_accel +
               w.lat_jerk * o.lat_jerk + w.progress * o.progress_lost / c.prediction.dt_s +
               w.speed_deficit * o.speed_deficit + w.lane_keeping * o.lane_keeping +
               w.road_keeping * o.road_keeping + w.constraint_violation * o.violations;
  // Off (the paper's cost), nothing is added, so the sum keeps its bits.
  if (previous) sum += c.stickiness * o.stickiness;
  return sum;
}

// III.A and III.B against every opponent not culled, added to `sum` in the opponents'
// order; stops once the sum reaches `bound`.
double opponent_terms(const CostContext& c, CostScratch& s, std::span<const TrajectoryPoint> own,
                      double sum, double bound) {
  const std::size_t n = own.size();
  RunBounds runs;
  const Bounds box = run_bounds_of(
      n, [&](std::size_t i) { return own[i].state.x; },
      [&](std::size_t i) { return own[i].state.y; }, runs);
  // The candidate's rectangle's half extent across the road (Track::max_abs_sin).
  const HeadingMaxima h = heading_maxima(
      n, [&](std::size_t i) { return own[i].sin_h; }, [&](std::size_t i) { return own[i].cos_h; });
  const double own_extent = s.own_half_length_m * h.abs_sin + s.own_half_width_m * h.abs_cos;
  for (const int k : near_opponents(c, box, s)) {
    const auto q = static_cast<std::size_t>(k);
    const Opponent& op = c.opponents[q];
    // Two rectangles whose extents across the road are apart cannot overlap; the
    // margin keeps that far above the rounding of boxes_overlap's axis tests.
    const double reach_y =
        std::max(s.lateral_y[q], std::min(s.circle_y[q], own_extent + s.extent_y[q])) + kMarginM;
    if (culled(box, op.track->bounds, s.reach_x[q], reach_y)) continue;
    if (op.track->points.size() == n && culled(runs, op.track->run_bounds, s.reach_x[q], reach_y))
      continue;
    const PairGeometry& g = s.geometry[q];
    const std::size_t start = kept_points(s, q);
    const std::span<PairSums> sums(s.pairs.data() + q * n, n);
    const int kept_hit = s.hits[q];
    const PairSums fin = pair_terms(own, *op.track, g, start,
                                    start > 0 ? sums[start - 1] : PairSums{}, sums, s.hits[q]);
    s.stamp[q] = s.candidate;
    const int hit = s.hits[q];
    if (hit >= 0 && (hit != kept_hit || static_cast<std::size_t>(hit) >= start)) {
      const auto i = static_cast<std::size_t>(hit);
      s.severity[q] = hit_severity(own[i], op.track->points[i]);
    }
    const double overlap = g.overlap ? op.overlap_weight * fin.sum : 0.0;
    const double collision = g.collision && hit >= 0 ? op.collision_weight * s.severity[q] : 0.0;
    sum += overlap + collision;
    if (sum >= bound) return sum;
  }
  return sum;
}

}  // namespace

double total(const CostContext& c, std::span<const Controls> blocks, CostScratch& s, double bound) {
  const std::size_t from = first_changed_point(blocks, s);
  predict_from(c.start, blocks, s.point_block, c.prediction.dt_s, from, s.points);
  s.blocks.assign(blocks.begin(), blocks.end());
  ++s.candidate;
  s.changed_from.push_back(static_cast<std::uint32_t>(from));
  const std::span<const TrajectoryPoint> own(s.points);
  const double sum = own_terms(c, s, own, from);
  if (sum >= bound) return sum;
  return opponent_terms(c, s, own, sum, bound);
}

}  // namespace dvp::sim::cost
