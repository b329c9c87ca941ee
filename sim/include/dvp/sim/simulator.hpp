#pragma once
// Runs a scenario to its end and records every step (II.E two-phase stepping).
#include "dvp/record/record.hpp"
#include "dvp/record/scenario.hpp"

namespace dvp::sim {

struct SimulatorOptions {
  // MEVs plan in parallel on this many threads (0: all cores). Results do not depend
  // on it: every MEV plans from the frozen previous-step snapshot.
  int threads = 0;
};

record::RunRecord simulate(const record::Scenario& scenario, const SimulatorOptions& options = {});

}  // namespace dvp::sim
