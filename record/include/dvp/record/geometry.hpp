#pragma once
// Oriented-rectangle geometry for III.B collisions (vehicles as rectangles of their
// length and width at their heading): the loader's overlap check, the simulator's
// collisions, the reports' gaps and the drawing code's extents all use these.
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "dvp/record/vehicle.hpp"

namespace dvp::record {

struct OrientedBox {
  Eigen::Vector2d centre{0.0, 0.0};
  double heading = 0.0;      // rad from +x, the direction of the length
  double half_length = 0.0;  // m
  double half_width = 0.0;   // m
};

// The rectangle a vehicle of `spec` covers at (x, y) with `heading`, and in `state`.
inline OrientedBox vehicle_box(const VehicleSpec& spec, double x, double y, double heading) {
  return {{x, y}, heading, spec.length_m / 2, spec.width_m / 2};
}
inline OrientedBox vehicle_box(const VehicleSpec& spec, const VehicleState& state) {
  return vehicle_box(spec, state.x, state.y, state.heading);
}

// The four corners of `box`, counter-clockwise from the front left (front is along the
// heading, left is +90 degrees from it).
std::array<Eigen::Vector2d, 4> corners(const OrientedBox& box);

// The distance between two boxes' outlines in m, 0 when they overlap.
double box_gap_m(const OrientedBox& a, const OrientedBox& b);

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
