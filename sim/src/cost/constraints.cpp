#include "constraints.hpp"

namespace dvp::sim::cost {

double constraints(std::span<const TrajectoryPoint> own, const ConstraintLimits& l, double weight) {
  OwnSums s;
  for (const auto& p : own) add_violation(s, p, l);
  return weight * s.violations;
}

}  // namespace dvp::sim::cost
