// The criterion kinds a scenario's [[expect]] tables may use, their fields, and the
// check that a criterion fits its scenario (used by the scenario loader and the run
// record reader alike, so both refuse the same criteria with the same words).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dvp/record/criterion.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::record {
namespace {

using T = FieldType;

FieldSpec bound(const char* key) { return {key, T::kNumber}; }

const std::vector<KindSpec> kKinds = {
    {"trajectory",
     "a broadcast trajectory at one step: its dy (last point's y minus the vehicle's), |dy| or end "
     "speed",
     {{"vehicle", T::kId, true, {}, true},
      {"step", T::kInteger, true},
      {"of", T::kWord, true, {"planned", "desired"}},
      {"measure", T::kWord, true, {"dy", "abs_dy", "end_speed"}},
      bound("min"),
      bound("max")},
     true},
    {"motion",
     "one vehicle over the run: its least acceleration or speed, final speed, or largest |y - y0|",
     {{"vehicle", T::kId, true},
      {"measure", T::kWord, true, {"min_accel", "min_speed", "final_speed", "max_lateral_offset"}},
      bound("min"),
      bound("max")},
     true},
    {"count",
     "how many MEVs meet every condition given (speed kept, lane changed, braking, steering, final "
     "x)",
     {{"speed_kept_at_least", T::kNumber},
      {"changes_lane", T::kFlag},
      {"accel_at_most", T::kNumber},
      {"steers_at_least_m", T::kNumber},
      {"beyond_x_m", T::kNumber},
      bound("min"),
      bound("max")},
     true},
    {"no_collision",
     "no collision (of the vehicles listed, or of any vehicle)",
     {{"vehicles", T::kIds}}},
    {"passes",
     "the vehicles pass the obstacles (rear beyond the frontmost obstacle's front at the end), "
     "optionally in the order listed",
     {{"vehicles", T::kIds, true},
      {"obstacles", T::kIds, true},
      {"in_order", T::kFlag},
      {"margin_m", T::kNumber},
      bound("min"),
      bound("max")}},
    {"lane_change",
     "each vehicle ends in a lane other than its first (changes = true) or in its first",
     {{"vehicles", T::kIds, true}, {"changes", T::kFlag}}},
    {"enters_lane",
     "the vehicle's centre enters the lane, before any of `before` does",
     {{"vehicle", T::kId, true},
      {"lane", T::kInteger, true, {}, false, true},
      {"before", T::kIds}}},
    {"brakes_below",
     "the vehicle's speed falls below speed_mps at some step (ever = true) or never does",
     {{"vehicle", T::kId, true}, {"speed_mps", T::kNumber, true}, {"ever", T::kFlag}}},
    {"plan_flips",
     "how often the vehicle's planned choice between the gap lane and braking changes",
     {{"vehicle", T::kId, true, {}, true},
      {"lane", T::kInteger, true, {}, false, true},
      bound("min"),
      bound("max")},
     true},
    {"flip_run",
     "the longest run of consecutive steps over which every vehicle listed flips its gap choice",
     {{"vehicles", T::kIds, true, {}, true},
      {"lane", T::kInteger, true, {}, false, true},
      bound("min"),
      bound("max")},
     true},
    {"stranded",
     "at most max MEVs (of those listed, or of all) are stranded (criteria.hpp: slow with room to "
     "move)",
     {{"vehicles", T::kIds, false, {}, true}, {"max", T::kInteger}}},
};

bool is_integer(double v) { return std::isfinite(v) && v >= 0 && v == std::floor(v) && v < 1e9; }

const VehicleSetup* vehicle_named(const Scenario& sc, const std::string& id) {
  for (const auto& v : sc.vehicles) {
    if (v.spec.id == id) return &v;
  }
  return nullptr;
}

std::string words_of(const FieldSpec& f) {
  std::string s;
  for (const char* w : f.words) s += fmt::format("{}\"{}\"", s.empty() ? "" : ", ", w);
  return s;
}

// The problem with one field's value, or "".
std::string field_problem(const FieldSpec& f, const CriterionValue& v, const Scenario& sc) {
  const auto check_id = [&](const std::string& id) -> std::string {
    const auto* veh = vehicle_named(sc, id);
    if (!veh) return fmt::format("'{}': no vehicle '{}' in the scenario", f.key, id);
    if (f.mevs_only && veh->spec.kind != VehicleKind::kMev)
      return fmt::format("'{}': '{}' is an HDV; this kind needs an MEV (it reads broadcast plans)",
                         f.key, id);
    return "";
  };
  switch (f.type) {
    case T::kFlag:
      if (!std::holds_alternative<bool>(v)) return fmt::format("'{}' must be true or false", f.key);
      return "";
    case T::kNumber:
      if (!std::holds_alternative<double>(v) || !std::isfinite(std::get<double>(v)))
        return fmt::format("'{}' must be a finite number", f.key);
      return "";
    case T::kInteger: {
      if (!std::holds_alternative<double>(v) || !is_integer(std::get<double>(v)))
        return fmt::format("'{}' must be an integer >= 0", f.key);
      const double n = std::get<double>(v);
      if (f.lane && n >= sc.road.lanes)
        return fmt::format("'{}': lane {} is not on a {}-lane road (lanes are 0..{})", f.key, n,
                           sc.road.lanes, sc.road.lanes - 1);
      return "";
    }
    case T::kWord: {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) return fmt::format("'{}' must be a string", f.key);
      if (std::none_of(f.words.begin(), f.words.end(), [&](const char* w) { return *s == w; }))
        return fmt::format("'{}' must be one of {}, got \"{}\"", f.key, words_of(f), *s);
      return "";
    }
    case T::kId: {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) return fmt::format("'{}' must be a vehicle id (a string)", f.key);
      return check_id(*s);
    }
    case T::kIds: {
      const auto* list = std::get_if<std::vector<std::string>>(&v);
      if (!list || list->empty())
        return fmt::format("'{}' must be a non-empty list of vehicle ids", f.key);
      for (const auto& id : *list) {
        if (auto p = check_id(id); !p.empty()) return p;
      }
      return "";
    }
  }
  return "";
}

}  // namespace

double Criterion::number(std::string_view key, double fallback) const {
  const auto it = fields.find(key);
  return it == fields.end() ? fallback : std::get<double>(it->second);
}

bool Criterion::flag(std::string_view key, bool fallback) const {
  const auto it = fields.find(key);
  return it == fields.end() ? fallback : std::get<bool>(it->second);
}

std::string Criterion::word(std::string_view key) const {
  const auto it = fields.find(key);
  return it == fields.end() ? std::string() : std::get<std::string>(it->second);
}

std::vector<std::string> Criterion::ids(std::string_view key) const {
  const auto it = fields.find(key);
  if (it == fields.end()) return {};
  if (const auto* s = std::get_if<std::string>(&it->second)) return {*s};
  return std::get<std::vector<std::string>>(it->second);
}

const std::vector<KindSpec>& criterion_kinds() { return kKinds; }

const KindSpec* criterion_kind(std::string_view kind) {
  for (const auto& k : kKinds) {
    if (kind == k.kind) return &k;
  }
  return nullptr;
}

const FieldSpec* criterion_field(const KindSpec& kind, std::string_view key) {
  for (const auto& f : kind.fields) {
    if (key == f.key) return &f;
  }
  return nullptr;
}

std::string criterion_keys(const KindSpec& kind) {
  std::string s = "kind, paper";
  for (const auto& f : kind.fields) s += fmt::format(", {}", f.key);
  return s;
}

std::string criterion_problem(const Criterion& c, const Scenario& sc) {
  const KindSpec* k = criterion_kind(c.kind);
  if (!k) {
    std::string kinds;
    for (const auto& s : kKinds) kinds += fmt::format("{}{}", kinds.empty() ? "" : ", ", s.kind);
    return fmt::format("unknown kind \"{}\" (kinds: {})", c.kind, kinds);
  }
  if (c.paper.empty()) return "needs 'paper': the paper's section and what it says";
  for (const auto& [key, value] : c.fields) {
    const FieldSpec* f = criterion_field(*k, key);
    if (!f)
      return fmt::format("unknown key '{}' for kind \"{}\" (its keys: {})", key, c.kind,
                         criterion_keys(*k));
    if (auto p = field_problem(*f, value, sc); !p.empty()) return p;
  }
  for (const auto& f : k->fields) {
    if (f.required && !c.has(f.key)) return fmt::format("kind \"{}\" needs '{}'", c.kind, f.key);
  }
  if (k->bounded && !c.has("min") && !c.has("max"))
    return fmt::format("kind \"{}\" needs 'min' or 'max'", c.kind);
  if (c.has("min") && c.has("max") && c.number("min") > c.number("max"))
    return fmt::format("'min' {} is above 'max' {}", c.number("min"), c.number("max"));
  return "";
}

}  // namespace dvp::record
