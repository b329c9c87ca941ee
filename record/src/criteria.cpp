// Criteria on a run: the dispatch from a kind to its function, and what the kinds share.
#include "dvp/record/criteria.hpp"

#include <fmt/format.h>

#include <cmath>

#include "criteria_kinds.hpp"

namespace dvp::record {
namespace criteria {

std::size_t index_of(const RunRecord& run, const std::string& id) {
  const auto& v = run.scenario.vehicles;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i].spec.id == id) return i;
  }
  return v.size();  // never: criterion_problem has checked every id
}

const VehicleRecord& at(const RunRecord& run, std::size_t step, std::size_t vehicle) {
  return run.steps[step].vehicles[vehicle];
}

std::vector<std::size_t> mev_indices(const RunRecord& run) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < run.scenario.vehicles.size(); ++i) {
    if (run.scenario.vehicles[i].spec.kind == VehicleKind::kMev) out.push_back(i);
  }
  return out;
}

std::string joined(const std::vector<std::string>& ids) {
  std::string s;
  for (const auto& id : ids) s += (s.empty() ? "" : ", ") + id;
  return s;
}

std::string bounds_text(const Criterion& c) {
  const bool lo = c.has("min"), hi = c.has("max");
  if (lo && hi) return fmt::format(" in {}..{}", c.number("min"), c.number("max"));
  if (lo) return fmt::format(" >= {}", c.number("min"));
  if (hi) return fmt::format(" <= {}", c.number("max"));
  return "";
}

bool within_bounds(const Criterion& c, double measured) {
  if (std::isnan(measured)) return false;
  if (c.has("min") && !(measured >= c.number("min"))) return false;
  if (c.has("max") && !(measured <= c.number("max"))) return false;
  return true;
}

CriterionResult bounded(const Criterion& c, std::string description, double measured,
                        std::string detail) {
  return {std::move(description) + bounds_text(c),
          measured,
          within_bounds(c, measured),
          std::move(detail),
          {},
          {}};
}

}  // namespace criteria

namespace {

using Kind = CriterionResult (*)(const Criterion&, const RunRecord&);

struct Entry {
  const char* kind;
  Kind measure;
};

constexpr Entry kMeasures[] = {
    {"trajectory", criteria::trajectory},
    {"motion", criteria::motion},
    {"count", criteria::count},
    {"no_collision", criteria::no_collision},
    {"passes", criteria::passes},
    {"lane_change", criteria::lane_change},
    {"enters_lane", criteria::enters_lane},
    {"brakes_below", criteria::brakes_below},
    {"plan_flips", criteria::plan_flips},
    {"flip_run", criteria::flip_run},
    {"stranded", criteria::stranded},
};

}  // namespace

CriterionResult evaluate_criterion(const Criterion& c, const RunRecord& run) {
  CriterionResult r;
  r.description = c.kind;
  r.measured = NAN;
  r.paper = c.paper;
  r.open = c.open;
  if (run.steps.empty()) {
    r.detail = "the run has no steps";
    return r;
  }
  if (auto problem = criterion_problem(c, run.scenario); !problem.empty()) {
    r.detail = problem;
    return r;
  }
  for (const auto& e : kMeasures) {
    if (c.kind == e.kind) {
      r = e.measure(c, run);
      r.paper = c.paper;
      r.open = c.open;
      return r;
    }
  }
  r.detail = "no measure for this kind";
  return r;
}

std::vector<CriterionResult> evaluate_criteria(const RunRecord& run) {
  std::vector<CriterionResult> out;
  for (const auto& c : run.scenario.expect) out.push_back(evaluate_criterion(c, run));
  return out;
}

}  // namespace dvp::record
