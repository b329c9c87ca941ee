#pragma once
// Every cost weight (paper III) and optimiser setting (II.B) declared once: its key in
// weights.toml, a scenario's [weights] / [planner] tables, `--set` and run.json; the
// field it sets; its range, unit, paper section and one-line meaning; and whether
// `dvp tune` may vary it. The loader's checks, the run-record reader and writer, the
// tuner's lists and the table in docs/parameters.md all come from this list (a test
// keeps that table and scenarios/weights.toml in step with it). Defaults stay in
// scenarios/weights.toml, where each is explained at length.
#include <array>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "dvp/record/limits.hpp"
#include "dvp/record/planner_settings.hpp"
#include "dvp/record/weights.hpp"

namespace dvp::record {

struct ParameterInfo {
  std::string_view key;
  std::variant<double Weights::*, double PlannerSettings::*, int PlannerSettings::*> field;
  limits::Range range;
  std::string_view unit;   // of the quantity the weight multiplies, or of the setting
  std::string_view paper;  // the section or equation it implements, or "extension"
  std::string_view doc;
  bool tunable = true;  // dvp tune may vary it (a positive double whose 0 is not "off")
  // Added after run records froze their blocks: written into run.json only when not 0,
  // read as 0 when absent, so older records keep their bytes.
  bool recorded_only_when_on = false;

  bool planner() const { return !std::holds_alternative<double Weights::*>(field); }
  bool integer() const { return std::holds_alternative<int PlannerSettings::*>(field); }
};

namespace parameter_detail {
using W = Weights;
using P = PlannerSettings;
using limits::kWeight;
inline constexpr limits::Range kDistanceM{0.0, 1000.0};
inline constexpr limits::Range kAccelMps2{0.0, 50.0};
inline constexpr limits::Range kDecelOffMps2{0.0, 20.0};  // 0 turns the extension off

// In the order of scenarios/weights.toml: the weights, then the [planner] table. A
// constant, so it is whole before any other static is made.
inline constexpr std::array<ParameterInfo, 37> kRegistry{{
    {"overlap_hdv", &W::overlap_hdv, kWeight, "1/m^2", "III.A eq. (1)",
     "overlap with predicted HDV and obstacle trajectories"},
    {"overlap_planned", &W::overlap_planned, kWeight, "1/m^2", "III.A eq. (1)",
     "overlap with other MEVs' broadcast planned trajectories"},
    {"overlap_desired", &W::overlap_desired, kWeight, "1/m^2", "III.A eq. (1), III.C",
     "overlap with other MEVs' desired trajectories, times their importance K"},
    {"overlap_epsilon_m",
     &W::overlap_epsilon_m,
     {1e-3, 100.0},
     "m",
     "III.A",
     "floor on the distance d, against division by zero",
     false},
    {"overlap_max_distance_m", &W::overlap_max_distance_m, kDistanceM, "m", "III.A",
     "centre distance beyond which a point costs nothing", false},
    {"overlap_max_lateral_m", &W::overlap_max_lateral_m, kDistanceM, "m", "III.A",
     "|dy| beyond which a point costs nothing (side-by-side passes are free)", false},
    {"collision_hdv", &W::collision_hdv, kWeight, "m^2/s^2", "III.B eq. (2)",
     "collision with an HDV or obstacle, once per pair"},
    {"collision_mev", &W::collision_mev, kWeight, "m^2/s^2", "III.B eq. (2)",
     "collision with another MEV's planned trajectory (the paper's ethical hook)"},
    {"collision_desired", &W::collision_desired, kWeight, "m^2/s^2", "III.B, III.C",
     "collision with another MEV's desired trajectory, times its importance K"},
    {"collision_tolerance_m", &W::collision_tolerance_m, kDistanceM, "m", "III.B",
     "inflation of length and width while planning (not when scoring)", false},
    {"long_jerk", &W::long_jerk, kWeight, "(m/s^3)^2", "III.D eq. (4)",
     "longitudinal jerk, the acceleration control's rate"},
    {"forward_accel", &W::forward_accel, kWeight, "m^2/s^3", "III.D eq. (5)",
     "acceleration in the direction of travel"},
    {"lat_jerk", &W::lat_jerk, kWeight, "(rad/s^2)^2", "III.E eq. (6)",
     "steering change, the yaw control's rate"},
    {"progress", &W::progress, kWeight, "m/s^2", "III.F", "deceleration along the road"},
    {"speed_deficit", &W::speed_deficit, kWeight, "(m/s)^2", "extension of III.F",
     "speed below the vehicle's start speed (eq. (7)'s v_initial as a running cost); 0 = off", true,
     true},
    {"lane_keeping", &W::lane_keeping, kWeight, "m^2", "III.G",
     "squared distance from the nearest lane centre"},
    {"road_keeping", &W::road_keeping, kWeight, "m^2", "III.H",
     "squared distance beyond the road's edge"},
    {"constraint_violation", &W::constraint_violation, kWeight, "per point", "III.I",
     "fixed cost of each prediction point that breaks a constraint below", false},
    {"max_forward_accel", &W::max_forward_accel, kAccelMps2, "m/s^2", "III.I",
     "the constraint on forward acceleration", false},
    {"max_braking_decel", &W::max_braking_decel, kAccelMps2, "m/s^2", "III.I",
     "the constraint on braking deceleration", false},
    {"min_speed", &W::min_speed, limits::kSpeedMps, "m/s", "III.I",
     "the constraint on forward speed", false},
    {"max_yaw_rate",
     &W::max_yaw_rate,
     {0.0, 20.0},
     "rad/s",
     "III.I",
     "the constraint on yaw rate",
     false},
    {"halting", &W::halting, kWeight, "(m/s)^2", "IV.B.2 eq. (7)",
     "scoring only: speed lost by the end of a run", false},
    {"jerk_unit",
     &P::jerk_unit,
     {1e-3, 100.0},
     "m/s^3",
     "II.B",
     "longitudinal jerk per optimiser unit (the first step of each variable)",
     false},
    {"yaw_accel_unit",
     &P::yaw_accel_unit,
     {1e-4, 10.0},
     "rad/s^2",
     "II.B",
     "yaw acceleration per optimiser unit",
     false},
    {"tolerance",
     &P::tolerance,
     {1e-6, 10.0},
     "optimiser units",
     "II.B",
     "Twiddle converges when the sum of |step| falls below this",
     false},
    {"grow", &P::grow, {1.0, 10.0}, "factor", "II.B", "on a step that improved the cost", false},
    {"shrink",
     &P::shrink,
     {0.01, 0.99},
     "factor",
     "II.B",
     "on a step that did not (its sign flips too)",
     false},
    {"max_evaluations",
     &P::max_evaluations,
     {10, 1e6},
     "evaluations",
     "II.B",
     "per Twiddle run; a hard stop whose result is still used",
     false},
    {"brake_start_decel", &P::brake_start_decel, kDecelOffMps2, "m/s^2", "extension of II.B",
     "a third Twiddle run from braking straight to this deceleration; 0 = off", false},
    {"manoeuvre_starts",
     &P::manoeuvre_starts,
     {0, 1},
     "off/on",
     "extension of II.B",
     "a Twiddle run from the cheapest whole manoeuvre when it is cheaper; 0 = off",
     false,
     true},
    {"safe_default_decel", &P::safe_default_decel, kDecelOffMps2, "m/s^2", "extension of II.A",
     "brake straight instead of a plan that runs into something; 0 = off", false, true},
    {"safe_default_ahead",
     &P::safe_default_ahead,
     {0, 200},
     "prediction points",
     "extension of II.A",
     "also when braking after this many points of the plan would run into something; 0 = "
     "the plan only",
     false,
     true},
    {"safe_default_behind_s",
     &P::safe_default_behind_s,
     {0.0, 30.0},
     "s",
     "extension of II.A",
     "also when an HDV behind the plan's end would reach it within this time; 0 = off",
     false,
     true},
    {"noise",
     &P::noise,
     {0.0, 10.0},
     "optimiser units",
     "IV.C.2 remedy",
     "a uniform draw in [-noise, +noise] on every Twiddle start; 0 = off",
     false},
    {"stickiness", &P::stickiness, kWeight, "m^2", "IV.C.2 remedy",
     "squared distance from this vehicle's previous plan of the same mode; 0 = off"},
    {"lane_priority",
     &P::lane_priority,
     {0.0, 100.0},
     "factor",
     "IV.C.2 remedy",
     "weights on a sender in a higher lane times 1 + p, a lower one / (1 + p); 0 = off"},
}};
}  // namespace parameter_detail

inline const std::array<ParameterInfo, 37>& parameter_registry() {
  return parameter_detail::kRegistry;
}

// The registry's entry for `key` in the weights (planner = false) or [planner]; nullptr
// for a key that is neither.
inline const ParameterInfo* find_parameter(std::string_view key, bool planner) {
  for (const auto& p : parameter_registry())
    if (p.key == key && p.planner() == planner) return &p;
  return nullptr;
}

// The tunable parameter called `key`, weight or [planner] setting; nullptr for any other.
inline const ParameterInfo* find_tunable(std::string_view key) {
  for (const auto& p : parameter_registry())
    if (p.key == key && p.tunable) return &p;
  return nullptr;
}

// Calls f(key, field) for every weight of `w`, in file order (loader and writer).
template <typename W, typename F>
requires std::same_as<std::remove_const_t<W>, Weights>
void for_each_weight(W& w, F&& f) {
  for (const auto& p : parameter_registry())
    if (const auto* field = std::get_if<double Weights::*>(&p.field)) f(p.key.data(), w.**field);
}

// Calls f(key, field) for every setting of `s` (double or int), in file order.
template <typename S, typename F>
requires std::same_as<std::remove_const_t<S>, PlannerSettings>
void for_each_planner_setting(S& s, F&& f) {
  for (const auto& p : parameter_registry()) {
    if (const auto* d = std::get_if<double PlannerSettings::*>(&p.field)) f(p.key.data(), s.**d);
    if (const auto* i = std::get_if<int PlannerSettings::*>(&p.field)) f(p.key.data(), s.**i);
  }
}

// The Markdown table of docs/parameters.md, generated from the registry.
std::string parameters_markdown();

}  // namespace dvp::record
