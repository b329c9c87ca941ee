#pragma once
// III.G: lane-keeping, the squared distance to the nearest lane centre; no lane is
// preferred.
#include <array>
#include <span>

#include "dvp/record/limits.hpp"
#include "dvp/record/scenario.hpp"
#include "own_sums.hpp"
#include "record_names.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

// The lanes as Road::lane_at and lane_centre_m give them, without a division per point:
// lane_at does not fall as y grows, so a point is in lane k or above exactly when y is
// at least the least y that lane_at puts there, found once per road; the centres are
// lane_centre_m's, bit for bit.
inline constexpr int kMostLanes = static_cast<int>(limits::kLanes.max);
struct LaneCentres {
  int lanes = 1;
  std::array<double, kMostLanes> start{};  // start[k]: the least y with lane_at(y) >= k, k >= 1
  std::array<double, kMostLanes> centre{};
};
LaneCentres lane_centres(const Road& road);
// y - road.lane_centre_m(road.lane_at(y)), bit for bit.
inline double lane_error(const LaneCentres& l, double y) {
  int lane = 0;
  for (int k = 1; k < l.lanes; ++k) lane += y >= l.start[static_cast<std::size_t>(k)];
  return y - l.centre[static_cast<std::size_t>(lane)];
}
inline void add_lane_keeping(OwnSums& s, const TrajectoryPoint& p, const LaneCentres& lanes) {
  const double e = lane_error(lanes, p.state.y);
  s.lane_keeping += e * e;
}

// III.G: weight * sum (y - nearest lane centre)^2.
double lane_keeping(std::span<const TrajectoryPoint> own, const Road& road, double weight);

}  // namespace dvp::sim::cost
