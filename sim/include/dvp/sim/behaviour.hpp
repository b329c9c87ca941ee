#pragma once
// The paper's qualitative results as measurable checks on a recorded run (issue 3's
// table; II.A Fig. 1-3, IV.C Fig. 4-5). Used by the acceptance tests and by
// `dvp check`, which prints every measured value for tuning.
#include <string>
#include <vector>

#include "dvp/sim/record.hpp"

namespace dvp::sim {

struct BehaviourCheck {
  std::string name;      // e.g. "step 1: M1 desired dy >= +1.0 m"
  double measured = 0.0;
  bool pass = false;
};

// Checks for the use-case the run's scenario name belongs to (fig1_two_mevs[_full],
// fig2_..., fig3_..., fig4_..., fig5_race_symmetric, fig5_race_offset_5m, and issue 17's fig5_race_symmetric_mitigated); empty for
// any other scenario.
std::vector<BehaviourCheck> paper_checks(const RunRecord& run);

// Measures (lanes numbered from 0 at the lowest y; see issue 3 for the conventions).
// dy of a trajectory: its last point's y minus the vehicle's y at that step.
double trajectory_dy(const RunRecord& run, int step, const std::string& id, bool planned);
// End speed: distance between the last two points over the prediction step.
double trajectory_end_speed(const RunRecord& run, int step, const std::string& id, bool planned);

}  // namespace dvp::sim
