#include "importance.hpp"

#include <algorithm>

namespace dvp::sim::cost {

double importance(double desired_cost, double planned_cost) {
  if (!(planned_cost > 0.0)) return 0.0;
  return std::clamp(1.0 - desired_cost / planned_cost, 0.0, 1.0);
}

}  // namespace dvp::sim::cost
