#include "dvp/sim/simulator.hpp"

#include <fmt/format.h>

#include <thread>

#include "dvp/base/error.hpp"
#include "dvp/record/limits.hpp"
#include "outcome.hpp"
#include "record_names.hpp"
#include "simulation.hpp"

namespace dvp::sim {

RunRecord simulate(const Scenario& scenario, const SimulatorOptions& options) {
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  RunRecord record;
  record.scenario = scenario;
  Simulation sim(record.scenario);
  const int steps = scenario.steps();
  std::size_t mevs = 0;
  for (const auto& v : scenario.vehicles) mevs += v.spec.kind == VehicleKind::kMev ? 1 : 0;
  // What the planner does, counted as it goes (limits.hpp): each cost evaluation sums its
  // terms over the prediction points, for every vehicle and for the MEV's own trajectory.
  const double per_evaluation = static_cast<double>(scenario.vehicles.size() + 1) *
                                scenario.prediction.points / limits::kEvaluationsPerWorkUnit;
  double evaluations = 0.0;
  for (int k = 0; k <= steps; ++k) {
    sim.prepare();
    sim.plan(threads);
    for (std::size_t m = 0; m < mevs; ++m) evaluations += sim.result(m).evaluations;
    if (evaluations * per_evaluation > scenario.max_work.units) {
      throw InputError(
          scenario.name,
          fmt::format(
              "the planner passed the work limit of {:.3g} units at step {} of {} ({:.3g} cost "
              "evaluations x ({} vehicles + 1) x {} prediction points / {:g}); raise it with "
              "--max-work",
              scenario.max_work.units, k, steps, evaluations, scenario.vehicles.size(),
              scenario.prediction.points, limits::kEvaluationsPerWorkUnit));
    }
    record.steps.push_back(sim.record());
    if (k < steps) sim.commit(record.collisions);
  }
  record.outcome = score(record);
  return record;
}

}  // namespace dvp::sim
