#pragma once
// Why an MEV collision happened, judged from the run record alone, so a sweep
// can say which collisions the planner should have avoided.
//
// An MEV of a collision "could have braked" when, braking straight (heading held) at a
// constant deceleration from t = 0 while the other vehicle drives exactly as it did (and,
// after the collision step, carries on at the velocity it had before it), the two
// rectangles never overlap in the run, nor does it run into any third vehicle ahead of it
// as that one drove. The least such deceleration is found by bisection.
// A collision is:
// - avoidable by braking: some MEV of it could have braked at no more than
//   kAvoidableDecelFraction of its max_braking_decel (III.I), 8 m/s^2 by default; the
//   margin is for step 0, at which nothing is known yet, and for the jerk the planner
//   needs to reach a deceleration;
// - MEV-MEV: otherwise, when both vehicles are MEVs;
// - other: otherwise (an HDV or obstacle that braking alone could not have avoided).
#include <string_view>
#include <vector>

#include "dvp/record/record.hpp"

namespace dvp::record {

enum class CollisionClass { kAvoidableByBraking, kMevMev, kOther };
std::string_view to_string(CollisionClass c);

inline constexpr double kAvoidableDecelFraction = 0.8;

struct ClassifiedCollision {
  CollisionRecord collision;
  CollisionClass kind = CollisionClass::kOther;
  // The least straight deceleration (m/s^2) by which an MEV of it avoids it: +inf when
  // none up to kMaxBrakingSearchMps2 does.
  double braking_needed_mps2 = 0.0;
};

inline constexpr double kMaxBrakingSearchMps2 = 50.0;

// The collisions an MEV is in, in record order, each classified as above.
std::vector<ClassifiedCollision> classify_collisions(const RunRecord& record);

// The least deceleration from t = 0 by which vehicle `braking` (index in the scenario's
// order) braking straight avoids vehicle `other` as recorded; +inf when none up to
// kMaxBrakingSearchMps2 does, 0 when holding its speed already does.
double braking_needed(const RunRecord& record, std::size_t braking, std::size_t other,
                      int collision_step);

}  // namespace dvp::record
