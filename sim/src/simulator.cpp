#include "dvp/sim/simulator.hpp"

#include <thread>

#include "outcome.hpp"
#include "simulation.hpp"

namespace dvp::sim {

RunRecord simulate(const Scenario& scenario, const SimulatorOptions& options) {
  const int threads = options.threads > 0 ? options.threads
                                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  RunRecord record;
  record.scenario = scenario;
  Simulation sim(record.scenario);
  const int steps = scenario.steps();
  for (int k = 0; k <= steps; ++k) {
    sim.prepare();
    sim.plan(threads);
    record.steps.push_back(sim.record());
    if (k < steps) sim.commit(record.collisions);
  }
  record.outcome = score(record);
  return record;
}

}  // namespace dvp::sim
