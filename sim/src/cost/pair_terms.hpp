#pragma once
// III.A and III.B for one opponent, fused so each point's distance is computed once: the
// max-hold overlap's running sums and the first point whose inflated rectangles overlap.
#include <cstddef>
#include <span>

#include "overlap.hpp"
#include "trajectory.hpp"

namespace dvp::sim::cost {

struct PairSums {
  double held = 0.0;
  double sum = 0.0;
};
struct PairGeometry {
  OverlapThresholds thresholds;
  bool overlap = true;    // its weight is not 0 (else the term is 0 without summing)
  bool collision = true;  // its weight is not 0 (else no hit is looked for)
  // Half sizes of the planner's vehicle and of the other, grown by half the tolerance.
  double own_half_length_m = 0.0, own_half_width_m = 0.0;
  double other_half_length_m = 0.0, other_half_width_m = 0.0;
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

}  // namespace dvp::sim::cost
