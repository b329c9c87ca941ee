#pragma once
// A run record as tidy tables (`dvp export`, values in, text out), for pandas, R or a
// spreadsheet: one row per vehicle per step, and optionally a long table of every
// broadcast prediction point. Numbers are written in the shortest form that reads back
// to the same double, as run.json writes them, so a table read back holds exactly the
// record's values. A value the record does not hold (an HDV's importance, cost or mode)
// is an empty field (NaN in pandas).
#include <string>

#include "dvp/record/record.hpp"

namespace dvp::reports {

inline constexpr const char* kVehicleStepsCsvHeader =
    "step,t,id,kind,mode,x,y,heading,speed,accel,importance,planned_cost,desired_cost,collided";
// `trajectory` is planned or desired; point k (0-based) is predicted for
// t + (k + 1) * prediction.dt_s, the time in column t.
inline constexpr const char* kPredictedPointsCsvHeader = "step,id,trajectory,k,t,x,y";

std::string vehicle_steps_csv(const record::RunRecord& run);
std::string predicted_points_csv(const record::RunRecord& run);

}  // namespace dvp::reports
