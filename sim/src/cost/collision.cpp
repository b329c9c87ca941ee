#include <algorithm>
#include <cmath>

#include "dvp/sim/geometry.hpp"
#include "terms.hpp"

namespace dvp::sim::cost {

double collision_severity(double vax, double vay, double vbx, double vby) {
  const double dvx = vax - vbx, dvy = vay - vby;
  const double v_min = std::min(std::hypot(vax, vay), std::hypot(vbx, vby));
  return dvx * dvx + dvy * dvy + v_min * v_min / 4.0;
}

double collision(std::span<const TrajectoryPoint> own, double own_half_length_m, double own_half_width_m,
                 const Track& other, double weight, double inflation_m) {
  if (weight == 0.0) return 0.0;
  const double hla = own_half_length_m + inflation_m / 2, hwa = own_half_width_m + inflation_m / 2;
  const double hlb = other.half_length_m + inflation_m / 2, hwb = other.half_width_m + inflation_m / 2;
  for (std::size_t i = 0; i < own.size(); ++i) {
    const auto& a = own[i];
    const auto& b = other.points[i];
    const Eigen::Vector2d d(b.x - a.state.x, b.y - a.state.y);
    if (boxes_overlap(d, a.cos_h, a.sin_h, hla, hwa, b.cos_h, b.sin_h, hlb, hwb)) {
      return weight * collision_severity(a.state.speed * a.cos_h, a.state.speed * a.sin_h, b.vx, b.vy);
    }
  }
  return 0.0;
}

}  // namespace dvp::sim::cost
