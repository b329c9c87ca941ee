#pragma once
// One function per criterion kind (criterion_kinds.cpp lists them), grouped by file:
// criteria_plans.cpp (broadcast plans), criteria_motion.cpp (each vehicle's own motion),
// criteria_traffic.cpp (vehicles against each other). Each takes a criterion that fits
// the run's scenario (criterion_problem is empty) and measures it.
#include <optional>
#include <string>
#include <vector>

#include "dvp/record/criteria.hpp"

namespace dvp::record::criteria {

CriterionResult trajectory(const Criterion& c, const RunRecord& run);
CriterionResult plan_flips(const Criterion& c, const RunRecord& run);
CriterionResult flip_run(const Criterion& c, const RunRecord& run);

CriterionResult motion(const Criterion& c, const RunRecord& run);
CriterionResult brakes_below(const Criterion& c, const RunRecord& run);
CriterionResult lane_change(const Criterion& c, const RunRecord& run);
CriterionResult enters_lane(const Criterion& c, const RunRecord& run);
CriterionResult count(const Criterion& c, const RunRecord& run);

CriterionResult no_collision(const Criterion& c, const RunRecord& run);
CriterionResult passes(const Criterion& c, const RunRecord& run);
CriterionResult stranded(const Criterion& c, const RunRecord& run);

// Shared by the kinds.
std::size_t index_of(const RunRecord& run, const std::string& id);  // the scenario has it
const VehicleRecord& at(const RunRecord& run, std::size_t step, std::size_t vehicle);
std::vector<std::size_t> mev_indices(const RunRecord& run);
std::string joined(const std::vector<std::string>& ids);  // "M1, M2"
// " >= 1", " <= 0.3", " in 1..2": the criterion's min and max as text.
std::string bounds_text(const Criterion& c);
// `measured` within the criterion's min and max.
bool within_bounds(const Criterion& c, double measured);
// The result of a bounded kind: description + bounds, measured, pass by the bounds.
CriterionResult bounded(const Criterion& c, std::string description, double measured,
                        std::string detail = "");

}  // namespace dvp::record::criteria
