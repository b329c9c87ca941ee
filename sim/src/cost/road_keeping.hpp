#pragma once
// III.H: road-keeping, how far the vehicle's side is beyond the road's edges.
#include <algorithm>
#include <span>

#include "dvp/record/scenario.hpp"
#include "own_sums.hpp"
#include "record_names.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

// lo, hi: y_min + w/2 and y_max - w/2.
inline void add_road_keeping(OwnSums& s, const TrajectoryPoint& p, double lo, double hi) {
  const double e = std::max(0.0, lo - p.state.y) + std::max(0.0, p.state.y - hi);
  s.road_keeping += e * e;
}

// III.H: weight * sum e^2 with e how far y is beyond [y_min + w/2, y_max - w/2]
// (width only, not orientation).
double road_keeping(std::span<const TrajectoryPoint> own, const Road& road, double width_m,
                    double weight);

}  // namespace dvp::sim::cost
