#pragma once
// Behaviour profiles: what a scenario's `profile` key layers over the base weights and
// planner settings before its own [weights] and [planner] tables
// (docs/scenarios.md#profiles).
//
// - paper: the paper's planner as it stands (II-III), nothing changed. The paper's
//   use-cases pin it.
// - safe: the planner with the safety extensions the random-traffic studies measured
//   (docs/results/safety.md): braking straight as a third Twiddle start
//   (brake_start_decel) and the safe default on the executed plan (safe_default_decel),
//   both at kSafeDecelMps2, and contact with another MEV priced at
//   kSafeMevCollisionShare of contact with an HDV (III.B: "somewhat lower"), so that a
//   plan through another MEV's broadcast plan is not the cheap side-swipe the shipped
//   collision_mev makes it. A scenario file that names no profile gets it, and the files
//   `dvp generate` and `dvp import` write name none.
#include <optional>
#include <string_view>

#include "dvp/record/planner_settings.hpp"
#include "dvp/record/weights.hpp"

namespace dvp::record {

enum class Profile { kPaper, kSafe };

inline constexpr Profile kDefaultProfile = Profile::kSafe;
// 80 % of III.I's 10 m/s^2 braking limit, the margin the collision classes use.
inline constexpr double kSafeDecelMps2 = 8.0;
inline constexpr double kSafeMevCollisionShare = 0.5;

std::string_view to_string(Profile p);
// The profile named `name` ("paper", "safe"), or none.
std::optional<Profile> profile_named(std::string_view name);

// Sets what `p` changes; the rest of `weights` and `planner` is left as it is.
void apply_profile(Profile p, Weights& weights, PlannerSettings& planner);

}  // namespace dvp::record
