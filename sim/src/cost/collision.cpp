#include "collision.hpp"

#include <algorithm>
#include <cmath>

#include "pair_terms.hpp"

namespace dvp::sim::cost {

double collision_severity(double vax, double vay, double vbx, double vby) {
  const double dvx = vax - vbx, dvy = vay - vby;
  const double v_min = std::min(std::hypot(vax, vay), std::hypot(vbx, vby));
  return dvx * dvx + dvy * dvy + v_min * v_min / 4.0;
}

double hit_severity(const TrajectoryPoint& a, const TrackPoint& b) {
  return collision_severity(a.state.speed * a.cos_h, a.state.speed * a.sin_h, b.vx, b.vy);
}

double collision(std::span<const TrajectoryPoint> own, double own_half_length_m,
                 double own_half_width_m, const Track& other, double weight, double inflation_m) {
  if (weight == 0.0) return 0.0;
  int hit = -1;
  const PairGeometry g =
      pair_geometry({}, own_half_length_m, own_half_width_m, other, inflation_m, 0.0, weight);
  pair_terms(own, other, g, 0, {}, {}, hit);
  return hit < 0 ? 0.0
                 : weight * hit_severity(own[static_cast<std::size_t>(hit)],
                                         other.points[static_cast<std::size_t>(hit)]);
}

}  // namespace dvp::sim::cost
