#include "dvp/sim/geometry.hpp"

#include <cmath>

namespace dvp::sim {

bool boxes_overlap(Eigen::Vector2d d, double ca, double sa, double hla, double hwa, double cb,
                   double sb, double hlb, double hwb) {
  // Bounding circles first: most pairs are far apart.
  const double ra = hla * hla + hwa * hwa;
  const double rb = hlb * hlb + hwb * hwb;
  const double d2 = d.squaredNorm();
  if (d2 >= ra + rb + 2.0 * std::sqrt(ra * rb)) return false;
  const Eigen::Vector2d ua(ca, sa), va(-sa, ca), ub(cb, sb), vb(-sb, cb);
  // On each axis of A, A's half extent is its own half size; B's is its projection.
  auto separated = [&](const Eigen::Vector2d& axis, double own, const Eigen::Vector2d& o1,
                       double h1, const Eigen::Vector2d& o2, double h2) {
    return std::abs(d.dot(axis)) >= own + h1 * std::abs(o1.dot(axis)) + h2 * std::abs(o2.dot(axis));
  };
  return !(separated(ua, hla, ub, hlb, vb, hwb) || separated(va, hwa, ub, hlb, vb, hwb) ||
           separated(ub, hlb, ua, hla, va, hwa) || separated(vb, hwb, ua, hla, va, hwa));
}

bool boxes_overlap(const OrientedBox& a, const OrientedBox& b) {
  return boxes_overlap(b.centre - a.centre, std::cos(a.heading), std::sin(a.heading), a.half_length,
                       a.half_width, std::cos(b.heading), std::sin(b.heading), b.half_length,
                       b.half_width);
}

}  // namespace dvp::sim
