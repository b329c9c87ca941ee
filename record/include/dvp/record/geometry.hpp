#pragma once
// Oriented-rectangle geometry for III.B collisions (vehicles as rectangles of their
// length and width at their heading).
#include <Eigen/Core>
#include <cmath>

namespace dvp::record {

struct OrientedBox {
  Eigen::Vector2d centre{0.0, 0.0};
  double heading = 0.0;      // rad from +x, the direction of the length
  double half_length = 0.0;  // m
  double half_width = 0.0;   // m
};

// True when the interiors intersect (separating-axis test on the four edge normals).
// Boxes that only touch along an edge or at a corner do not overlap.
bool boxes_overlap(const OrientedBox& a, const OrientedBox& b);

// Same test with precomputed direction cosines, for the planner's inner loop. `ca`,
// `sa` are cos/sin of a's heading.
bool boxes_overlap(Eigen::Vector2d d, double ca, double sa, double hla, double hwa, double cb,
                   double sb, double hlb, double hwb);

// Its separating-axis part, for a caller that has made boxes_overlap's first test, the
// bounding circles', with the same bits (the planner's rectangle search): no
// edge normal of either box separates them.
inline bool boxes_overlap_on_axes(const Eigen::Vector2d& d, double ca, double sa, double hla,
                                  double hwa, double cb, double sb, double hlb, double hwb) {
  const Eigen::Vector2d ua(ca, sa), va(-sa, ca), ub(cb, sb), vb(-sb, cb);
  // On each axis of A, A's half extent is its own half size; B's is its projection.
  auto separated = [&](const Eigen::Vector2d& axis, double own, const Eigen::Vector2d& o1,
                       double h1, const Eigen::Vector2d& o2, double h2) {
    return std::abs(d.dot(axis)) >= own + h1 * std::abs(o1.dot(axis)) + h2 * std::abs(o2.dot(axis));
  };
  return !(separated(ua, hla, ub, hlb, vb, hwb) || separated(va, hwa, ub, hlb, vb, hwb) ||
           separated(ub, hlb, ua, hla, va, hwa) || separated(vb, hwb, ua, hla, va, hwa));
}

}  // namespace dvp::record
