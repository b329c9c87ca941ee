#include "dvp/record/profile.hpp"

namespace dvp::record {

std::string_view to_string(Profile p) { return p == Profile::kPaper ? "paper" : "safe"; }

std::optional<Profile> profile_named(std::string_view name) {
  if (name == "paper") return Profile::kPaper;
  if (name == "safe") return Profile::kSafe;
  return std::nullopt;
}

void apply_profile(Profile p, Weights& weights, PlannerSettings& planner) {
  if (p == Profile::kPaper) return;
  planner.brake_start_decel = kSafeDecelMps2;
  planner.safe_default_decel = kSafeDecelMps2;
  weights.collision_mev = kSafeMevCollisionShare * weights.collision_hdv;
}

}  // namespace dvp::record
