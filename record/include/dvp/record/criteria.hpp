#pragma once
// A scenario's acceptance criteria (its [[expect]] tables, criterion.hpp) measured on a
// run record: what `dvp check`, the acceptance tests, `dvp tune` and sweeps count. The
// kinds express the paper's qualitative results (II.A Fig. 1-3, IV.C Fig. 4-5) as
// measurable checks; each one is a function of criteria_kinds.hpp.
//
// Conventions: lanes are numbered from 0 at the lowest y and a vehicle is in the lane
// that holds its centre (Road::lane_at); "dy" of a trajectory is its last point's y
// minus the vehicle's y at that step; a vehicle's front and rear are x +- length / 2
// (the road runs along x).
#include <string>
#include <vector>

#include "dvp/record/record.hpp"

namespace dvp::record {

struct CriterionResult {
  std::string description;  // e.g. "step 1: M1 desired dy (m) >= 1"
  double measured = 0.0;    // NaN when nothing could be measured (see detail)
  bool pass = false;
  std::string detail;  // what explains the measure, e.g. "M2 at step 41, M1 never"; may be empty
  std::string paper;   // the criterion's `paper`
  std::string open;    // the criterion's `open`: a known deviation, expected to fail
  // What acceptance makes of it: a criterion holds, or fails as its `open` note expects.
  bool accepted() const { return open.empty() ? pass : !pass; }
};

// One criterion on one run. A criterion that does not fit the run's scenario (see
// criterion_problem) or asks for a step past the run's end fails, saying why; it never
// throws.
CriterionResult evaluate_criterion(const Criterion& c, const RunRecord& run);
// Every criterion of run.scenario.expect, in order.
std::vector<CriterionResult> evaluate_criteria(const RunRecord& run);

// Stranded MEVs. An MEV is stranded when, for at least kStrandedForS continuously, it
// is below kStrandedSpeedMps while it could move on: either
//  (a) its own lane is clear for at least kClearAheadM ahead of its front (no vehicle
//      in that lane whose rear is nearer), or
//  (b) an adjacent lane is free (no vehicle's centre in that lane from kFreeBehindM
//      behind to kFreeAheadM ahead of its centre) and at least kTurnOutRoomM separate
//      its front from the rear of the vehicle ahead in its own lane (room to turn out).
// A vehicle held up by traffic (no clear lane, or no room to pull out) is waiting, not
// stranded. Used by the `stranded` criterion and by sweeps (stranded_mevs).
inline constexpr double kStrandedSpeedMps = 0.1;
inline constexpr double kStrandedForS = 5.0;
inline constexpr double kClearAheadM = 20.0;
inline constexpr double kFreeBehindM = 10.0;
inline constexpr double kFreeAheadM = 20.0;
inline constexpr double kTurnOutRoomM = 1.5;

// The stranded MEVs' ids, in scenario order.
std::vector<std::string> stranded_mevs(const RunRecord& run);

}  // namespace dvp::record
