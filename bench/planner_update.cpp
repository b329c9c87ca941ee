// One vehicle-update: an MEV's planned + desired optimisations,
// each with both steering hints (II.A, II.B), on the 5-MEV use-case (Fig. 4) from a
// mid-manoeuvre snapshot. Prints the median time per update and cost evaluations, and
// the floor of that time with as many evaluations (BM_VehicleAlone).
//   build/bench/dvp_bench_planner --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "dvp/record/scenario.hpp"
#include "simulation.hpp"

namespace {

using dvp::sim::Simulation;

// Advances fig4_five_mevs to `step` exactly as simulate() does.
struct Snapshot {
  dvp::record::Scenario scenario =
      dvp::record::load_scenario(DVP_SOURCE_DIR "/scenarios/fig4_five_mevs.toml");
  std::vector<dvp::record::CollisionRecord> collisions;
  Simulation sim{scenario};
  explicit Snapshot(int step) {
    for (int k = 0; k < step; ++k) {
      sim.prepare();
      sim.plan(1);
      sim.record();
      sim.commit(collisions);
    }
    sim.prepare();
  }
};

void BM_VehicleUpdate(benchmark::State& state) {
  static Snapshot snap(static_cast<int>(state.range(0)));
  const auto m = static_cast<std::size_t>(state.range(1));
  int evaluations = 0;
  for (auto _ : state) {
    snap.sim.plan_one(m);
    evaluations = snap.sim.result(m).evaluations;
    benchmark::DoNotOptimize(snap.sim.result(m).planned.cost);
  }
  state.counters["evaluations"] = evaluations;
  state.counters["us_per_eval"] = benchmark::Counter(
      static_cast<double>(evaluations) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}
// Step 25 (1.0 s): every MEV sees all others and the obstacle. M1..M5 = 0..4.
BENCHMARK(BM_VehicleUpdate)
    ->ArgsProduct({{25}, {0, 1, 2, 3, 4}})
    ->ArgNames({"step", "mev"})
    ->Unit(benchmark::kMicrosecond);

// The floor under BM_VehicleUpdate with the same Twiddle: the same MEV's
// update from the same state and warm start with no other actor, so an evaluation only
// predicts the candidate and sums its own terms, which every evaluation with others
// does too. `floor` is that time per evaluation times the evaluations of the update
// with the others: with as many evaluations, no faster pair terms bring it lower.
void BM_VehicleAlone(benchmark::State& state) {
  static Snapshot snap(static_cast<int>(state.range(0)));
  const auto m = static_cast<std::size_t>(state.range(1));
  snap.sim.plan_one(m);
  const int with_others = snap.sim.result(m).evaluations;
  dvp::sim::PlanInput in = snap.sim.plan_input(m);
  in.planned_opponents = in.desired_opponents = {};
  in.cells = nullptr;
  in.first_planned = in.first_desired = {};
  dvp::sim::PlannerScratch scratch;
  int evaluations = 0;
  for (auto _ : state) {
    const dvp::sim::PlanResult r = dvp::sim::plan_update(in, snap.scenario.planner, scratch);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.planned.cost);
  }
  const auto runs = static_cast<double>(state.iterations());
  state.counters["evaluations"] = evaluations;
  state.counters["us_per_eval"] = benchmark::Counter(
      static_cast<double>(evaluations) * runs,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
  state.counters["floor"] = benchmark::Counter(
      static_cast<double>(evaluations) * runs / with_others,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}
BENCHMARK(BM_VehicleAlone)
    ->ArgsProduct({{25}, {0, 1, 2, 3, 4}})
    ->ArgNames({"step", "mev"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
