#pragma once
// The simulator reads scenarios and writes run records in nearly every line, so its code
// uses the record layer's names (Scenario, VehicleState, RunRecord, ...) as its own.
namespace dvp::record {}

namespace dvp::sim {
using namespace dvp::record;
}  // namespace dvp::sim
