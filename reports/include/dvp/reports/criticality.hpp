#pragma once
// Criticality measures as CommonRoad-CriMe and esmini users read them, per MEV and per
// run, from a RunRecord alone: time-to-collision (TTC) and time headway (THW) to the
// vehicle ahead in the same lane, and the time spent below a TTC threshold (time exposed
// TTC). Along the road (+x), bumper to bumper:
//   gap     = x_ahead - x - (length + length_ahead) / 2
//   TTC     = gap / (v - v_ahead)   only while closing in (v > v_ahead)
//   THW     = gap / v               only while moving (v > 0)
// with v the speed along x (speed * cos heading). "The same lane" is the lane holding
// each centre (Road::lane_at); the vehicle ahead is the nearest one in it whose rear is
// ahead of the front (gap > 0: one alongside, as in a lane change, is not ahead), an MEV
// or an HDV. A collided MEV is halted (II.B.1) and measured no more.
#include <optional>
#include <string>
#include <vector>

#include "dvp/record/record.hpp"

namespace dvp::reports {

// The threshold of the time below it (s): the usual 1.5 s of time-exposed TTC studies.
inline constexpr double kTtcThresholdS = 1.5;

struct Criticality {
  std::optional<double> min_ttc_s;  // none: never closing in on a vehicle ahead in its lane
  std::optional<double> min_thw_s;  // none: never moving behind a vehicle in its lane
  double ttc_below_s = 0.0;  // time with TTC below kTtcThresholdS (a run's: summed over MEVs)
  friend bool operator==(const Criticality&, const Criticality&) = default;
};

struct MevCriticality {
  std::string id;
  Criticality measures;
};

// One MEV's TTC and THW at one step; none where they are undefined (as above: nothing
// ahead in its lane, not closing in, not moving, or collided).
struct StepCriticality {
  std::optional<double> ttc_s;
  std::optional<double> thw_s;
  friend bool operator==(const StepCriticality&, const StepCriticality&) = default;
};

// The MEVs' ids in scenario order: the order of every per-MEV result here.
std::vector<std::string> mev_ids(const record::RunRecord& run);

// Per entry of run.steps, one entry per MEV: the values the report's TTC and THW plots
// draw, and from which mev_criticality takes its minima and times below the threshold.
std::vector<std::vector<StepCriticality>> criticality_over_time(const record::RunRecord& run);

// One entry per MEV, in scenario order.
std::vector<MevCriticality> mev_criticality(const record::RunRecord& run);
// The smallest TTC and THW of any MEV, and the times below the threshold summed.
Criticality run_criticality(const std::vector<MevCriticality>& mevs);

}  // namespace dvp::reports
