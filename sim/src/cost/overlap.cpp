#include "overlap.hpp"

#include "pair_terms.hpp"

namespace dvp::sim::cost {

double overlap(std::span<const TrajectoryPoint> own, const Track& other, double weight,
               const OverlapThresholds& t) {
  if (weight == 0.0) return 0.0;
  int hit = -1;
  const PairGeometry g = pair_geometry(t, 0.0, 0.0, other, 0.0, weight, 0.0);
  return weight * pair_terms(own, other, g, 0, {}, {}, hit).sum;
}

}  // namespace dvp::sim::cost
