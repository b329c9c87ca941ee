#pragma once
// III.B, eq. (2): collision, priced by the severity at the first overlapping time.
#include <span>

#include "trajectory.hpp"

namespace dvp::sim::cost {

// weight * (|v_A - v_B|^2 + v_min^2 / 4) at the first matched time at which the
// rectangles overlap (each length and width grown by `inflation_m`); 0 if they never do.
// Counted once per pair. Found by pair_terms.
double collision(std::span<const TrajectoryPoint> own, double own_half_length_m,
                 double own_half_width_m, const Track& other, double weight, double inflation_m);

// Eq. (2) for two states (used both by `collision` and for scoring real collisions).
double collision_severity(double vax, double vay, double vbx, double vby);
// Eq. (2) at a hit point.
double hit_severity(const TrajectoryPoint& a, const TrackPoint& b);

}  // namespace dvp::sim::cost
