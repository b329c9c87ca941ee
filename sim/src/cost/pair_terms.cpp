#include "pair_terms.hpp"

#include <algorithm>
#include <cmath>

#include "dvp/record/geometry.hpp"
#include "record_names.hpp"

namespace dvp::sim::cost {

PairGeometry pair_geometry(const OverlapThresholds& thresholds, double own_half_length_m,
                           double own_half_width_m, const Track& other, double inflation_m,
                           double overlap_weight, double collision_weight) {
  PairGeometry g{thresholds, overlap_weight != 0.0, collision_weight != 0.0};
  g.own_half_length_m = own_half_length_m + inflation_m / 2;
  g.own_half_width_m = own_half_width_m + inflation_m / 2;
  g.other_half_length_m = other.half_length_m + inflation_m / 2;
  g.other_half_width_m = other.half_width_m + inflation_m / 2;
  // The same expression as boxes_overlap's first test, so it rejects the same points.
  const double ra =
      g.own_half_length_m * g.own_half_length_m + g.own_half_width_m * g.own_half_width_m;
  const double rb =
      g.other_half_length_m * g.other_half_length_m + g.other_half_width_m * g.other_half_width_m;
  g.circle_d2 = ra + rb + 2.0 * std::sqrt(ra * rb);
  return g;
}

namespace {

// Rectangles whose extents along the road's x or y axis are apart by more than a
// millimetre do not overlap; boxes_overlap's own axes then separate them by far more than
// its rounding, so skipping it changes no result. Neighbours in the next lane, side by
// side, mostly end here.
bool apart_along_the_road_axes(const TrajectoryPoint& a, const TrackPoint& b,
                               const PairGeometry& g) {
  constexpr double kMarginM = 1e-3;
  const double ca = std::abs(a.cos_h), sa = std::abs(a.sin_h), cb = std::abs(b.cos_h),
               sb = std::abs(b.sin_h);
  const double reach_x = g.own_half_length_m * ca + g.own_half_width_m * sa +
                         g.other_half_length_m * cb + g.other_half_width_m * sb;
  const double reach_y = g.own_half_length_m * sa + g.own_half_width_m * ca +
                         g.other_half_length_m * sb + g.other_half_width_m * cb;
  return std::abs(a.state.x - b.x) > reach_x + kMarginM ||
         std::abs(a.state.y - b.y) > reach_y + kMarginM;
}

}  // namespace

PairSums pair_terms(std::span<const TrajectoryPoint> own, const Track& other, const PairGeometry& g,
                    std::size_t from, PairSums s, std::span<PairSums> sums, int& hit) {
  const OverlapThresholds& t = g.thresholds;
  const double max_d2 = t.max_distance_m * t.max_distance_m;
  const double min_d2 = t.epsilon_m * t.epsilon_m;
  if (hit >= static_cast<int>(from)) hit = -1;
  // (b - a)'s squared norm in boxes_overlap: the same bits (squares of a negation).
  auto d2_at = [&](std::size_t i, double& dy) {
    const double dx = own[i].state.x - other.points[i].x;
    dy = own[i].state.y - other.points[i].y;
    return dx * dx + dy * dy;
  };
  // III.A and III.B in loops of their own: with no call in it, the overlap loop carries
  // its running sums in registers, and the threshold is a select, not a branch that
  // traffic makes unpredictable. Same expressions, so the same bits.
  double held = s.held, sum = s.sum;
  // Whether some point from `from` on is inside the bounding circles' reach, the
  // collision loop's first test: with the same d2 bits, none means that loop finds no
  // hit, so it is not run. Neighbours a row ahead or behind mostly end here.
  bool any_close = !g.overlap;
  if (g.overlap) {
    for (std::size_t i = from; i < own.size(); ++i) {
      double dy;
      const double d2 = d2_at(i, dy);
      const double near = std::max(held, 1.0 / std::max(d2, min_d2));
      const bool counted = (d2 <= max_d2) & (std::abs(dy) <= t.max_lateral_m);
      held = counted ? near : held;
      sum += held;
      any_close |= d2 < g.circle_d2;
      if (!sums.empty()) sums[i] = {held, sum};
    }
  }
  if (g.collision && hit < 0 && any_close) {
    for (std::size_t i = from; i < own.size(); ++i) {
      double dy;
      const auto& a = own[i];
      const auto& b = other.points[i];
      if (!(d2_at(i, dy) < g.circle_d2) || apart_along_the_road_axes(a, b, g)) continue;
      if (boxes_overlap_on_axes(Eigen::Vector2d(b.x - a.state.x, b.y - a.state.y), a.cos_h, a.sin_h,
                                g.own_half_length_m, g.own_half_width_m, b.cos_h, b.sin_h,
                                g.other_half_length_m, g.other_half_width_m)) {
        hit = static_cast<int>(i);
        break;
      }
    }
  }
  return {held, sum};
}

}  // namespace dvp::sim::cost
