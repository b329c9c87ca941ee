#pragma once
// The cost terms of paper III, one function each. Each takes the candidate's predicted
// points (`own`, at t + (i+1) dt) and returns its weighted contribution; the planner sums
// them (total.cpp). None allocates. Each sum over points is a running sum (the structs
// below), so total.cpp can keep it after every point and sum a candidate that differs
// only from some point on again from there, bit for bit
// (docs/design.md#exact-shortcuts-in-the-cost).
#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "dvp/record/limits.hpp"
#include "dvp/record/scenario.hpp"
#include "record_names.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

// III.A's thresholds (weights.toml's overlap_epsilon_m, _max_distance_m, _max_lateral_m).
struct OverlapThresholds {
  double epsilon_m;       // floor on the distance
  double max_distance_m;  // centre distance beyond which a point costs nothing
  double max_lateral_m;   // |dy| beyond which a point costs nothing
};

// III.A and III.B for one opponent, fused so each point's distance is computed once: the
// max-hold overlap's running sums and the first point whose inflated rectangles overlap.
struct PairSums {
  double held = 0.0;
  double sum = 0.0;
};
struct PairGeometry {
  OverlapThresholds thresholds;
  bool overlap = true;    // its weight is not 0 (else the term is 0 without summing)
  bool collision = true;  // its weight is not 0 (else no hit is looked for)
  double hla = 0.0, hwa = 0.0, hlb = 0.0, hwb = 0.0;  // half sizes, grown by half the tolerance
  double circle_d2 = 0.0;  // boxes_overlap's bounding-circle test, computed once per pair
};
PairGeometry pair_geometry(const OverlapThresholds& thresholds, double own_half_length_m,
                           double own_half_width_m, const Track& other, double inflation_m,
                           double overlap_weight, double collision_weight);
// Sums points from..own.size()-1 on from `start` (the sums after point from - 1), writing
// each point's sums into `sums` when it is not empty, and returns the last. `hit` is the
// first overlapping point, -1 for none; one at or after `from` is looked for again.
PairSums pair_terms(std::span<const TrajectoryPoint> own, const Track& other, const PairGeometry& g,
                    std::size_t from, PairSums start, std::span<PairSums> sums, int& hit);
// Eq. (2) at a hit point.
double hit_severity(const TrajectoryPoint& a, const TrackPoint& b);

// III.A, eq. (1): weight * sum_i h_i with h_i = max_{j<=i} 1/d_j^2 (the max-hold trick:
// a close approach keeps counting for the rest of the horizon).
double overlap(std::span<const TrajectoryPoint> own, const Track& other, double weight,
               const OverlapThresholds& thresholds);

// III.B, eq. (2): weight * (|v_A - v_B|^2 + v_min^2 / 4) at the first matched time at
// which the rectangles overlap (each length and width grown by `inflation_m`); 0 if
// they never do. Counted once per pair.
double collision(std::span<const TrajectoryPoint> own, double own_half_length_m,
                 double own_half_width_m, const Track& other, double weight, double inflation_m);

// Eq. (2) for two states (used both by `collision` and for scoring real collisions).
double collision_severity(double vax, double vay, double vbx, double vby);

// III.C, eq. (3): K = 1 - C(desired) / C(planned), clamped to [0, 1] (0 when the planned
// cost is not positive).
double importance(double desired_cost, double planned_cost);

// The running sums of the own-trajectory terms (III.D-III.I) through some point.
struct OwnSums {
  double long_jerk = 0.0, forward_accel = 0.0, lat_jerk = 0.0;
  double progress_prev_vx = 0.0,
         progress_lost = 0.0;  // III.F: the x-velocity before the next point
  double speed_deficit = 0.0;
  double lane_keeping = 0.0, road_keeping = 0.0;
  double stickiness = 0.0;
  int violations = 0;
};
// III.I's limits (weights.toml's max_forward_accel, max_braking_decel, min_speed, max_yaw_rate).
struct ConstraintLimits {
  double max_forward_accel;  // m/s^2
  double max_braking_decel;  // m/s^2
  double min_speed;          // m/s
  double max_yaw_rate;       // rad/s
};
inline void add_long_jerk(OwnSums& s, const TrajectoryPoint& p) {
  s.long_jerk += p.controls.jerk * p.controls.jerk;
}
inline void add_lat_jerk(OwnSums& s, const TrajectoryPoint& p) {
  s.lat_jerk += p.controls.yaw_accel * p.controls.yaw_accel;
}
inline void add_forward_accel(OwnSums& s, const TrajectoryPoint& p) {
  const double av = p.state.accel * p.state.speed;
  if (av > 0.0) s.forward_accel += av;
}
inline void add_progress(OwnSums& s, const TrajectoryPoint& p) {
  const double vx = p.state.speed * p.cos_h;
  s.progress_lost += std::max(0.0, s.progress_prev_vx - vx);
  s.progress_prev_vx = vx;
}
// III.F extended to the speed lost rather than its rate (speed_deficit.cpp): `cruise` is
// the speed the vehicle keeps when nothing is in its way.
inline void add_speed_deficit(OwnSums& s, const TrajectoryPoint& p, double cruise) {
  const double d = std::max(0.0, cruise - p.state.speed * p.cos_h);
  s.speed_deficit += d * d;
}
// III.G's lanes as Road::lane_at and lane_centre_m give them, without a division per
// point: lane_at does not fall as y grows, so a point is in lane
// k or above exactly when y is at least the least y that lane_at puts there, found once
// per road; the centres are lane_centre_m's, bit for bit.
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
// lo, hi: III.H's y_min + w/2 and y_max - w/2.
inline void add_road_keeping(OwnSums& s, const TrajectoryPoint& p, double lo, double hi) {
  const double e = std::max(0.0, lo - p.state.y) + std::max(0.0, p.state.y - hi);
  s.road_keeping += e * e;
}
// IV.C.2's "stickiness": q is the point of the vehicle's own previous plan at
// the same time.
inline void add_stickiness(OwnSums& s, const TrajectoryPoint& p, const TrackPoint& q) {
  const double dx = p.state.x - q.x, dy = p.state.y - q.y;
  s.stickiness += dx * dx + dy * dy;
}
inline void add_violation(OwnSums& s, const TrajectoryPoint& p, const ConstraintLimits& l) {
  const auto& v = p.state;
  s.violations += (v.accel > l.max_forward_accel || v.accel < -l.max_braking_decel ||
                   v.speed < l.min_speed || std::abs(v.yaw_rate) > l.max_yaw_rate);
}

// III.D, eq. (4): weight * sum c_a^2.
double long_jerk(std::span<const TrajectoryPoint> own, double weight);
// III.D, eq. (5): weight * sum a*v over points where a and v have the same sign.
double forward_accel(std::span<const TrajectoryPoint> own, double weight);
// III.E, eq. (6): weight * sum c_s^2.
double lat_jerk(std::span<const TrajectoryPoint> own, double weight);
// III.F: weight * sum max(0, -(vx_i - vx_{i-1}) / dt), deceleration along +x only;
// `start_vx` is the x-velocity before the first point.
double progress(std::span<const TrajectoryPoint> own, double start_vx, double dt_s, double weight);
// III.F extended: weight * sum max(0, cruise - vx)^2, how far the x-velocity falls short
// of the vehicle's cruise speed at each point ((m/s)^2).
double speed_deficit(std::span<const TrajectoryPoint> own, double cruise_mps, double weight);
// III.G: weight * sum (y - nearest lane centre)^2; no lane is preferred.
double lane_keeping(std::span<const TrajectoryPoint> own, const Road& road, double weight);
// III.H: weight * sum e^2 with e how far y is beyond [y_min + w/2, y_max - w/2]
// (width only, not orientation).
double road_keeping(std::span<const TrajectoryPoint> own, const Road& road, double width_m,
                    double weight);

// IV.C.2's memory of the trajectory chosen at the previous step:
// weight * sum_i |p_i - q_i|^2 with q_i the vehicle's own previous trajectory of the same
// mode, time-aligned to this plan's points (m^2).
double stickiness(std::span<const TrajectoryPoint> own, const Track& previous, double weight);

// III.I: weight for every point that breaks any limit.
double constraints(std::span<const TrajectoryPoint> own, const ConstraintLimits& limits,
                   double weight);

}  // namespace dvp::sim::cost
