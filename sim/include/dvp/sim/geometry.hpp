#pragma once
// Oriented-rectangle geometry for III.B collisions (vehicles as rectangles of their
// length and width at their heading).
#include <Eigen/Core>

namespace dvp::sim {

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

}  // namespace dvp::sim
