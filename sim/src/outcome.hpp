#pragma once
#include "dvp/record/record.hpp"
#include "record_names.hpp"

namespace dvp::sim {

// IV.B.2: the collision cost of each MEV's first collision (eq. (2), un-inflated) plus
// the halting cost eq. (7) between the first and last recorded speeds.
Outcome score(const RunRecord& record);

}  // namespace dvp::sim
