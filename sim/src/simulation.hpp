#pragma once
// The closed loop as explicit phases (II.E; RVO2's doStep): prepare() builds what every
// MEV can know of the previous step (sensed HDVs, the messages broadcast then); plan()
// runs every MEV's update from that frozen view; record() makes the step's record and
// the messages; commit() applies all commands at once and resolves collisions.
// simulate() drives it; the benchmark times plan_one() on a mid-run snapshot.
#include <memory>
#include <optional>
#include <vector>

#include "dvp/sim/record.hpp"
#include "cost/opponents.hpp"
#include "planner.hpp"
#include "worker_pool.hpp"

namespace dvp::sim {

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);

  int step() const { return step_; }

  void prepare();
  void plan(int threads);
  // One MEV's update into its result slot with worker `worker`'s scratch (of plan()'s
  // last thread count; 0 always exists); safe to call concurrently for different m and
  // different workers.
  void plan_one(std::size_t m, int worker = 0);
  const PlanResult& result(std::size_t m) const { return results_[m]; }
  StepRecord record();
  void commit(std::vector<CollisionRecord>& collisions);

 private:
  struct Actor {
    VehicleSpec spec;
    VehicleState state;
    bool collided = false;
  };
  // What an MEV broadcast: its states at t_b + j dt, j = 0..n (j = 0: when it planned).
  struct Message {
    std::vector<VehicleState> planned;
    std::vector<VehicleState> desired;
    double importance = 0.0;
  };

  const Scenario& sc_;
  int step_ = 0;
  double phase_s_ = 0.0;
  std::vector<Actor> actors_;
  std::vector<std::size_t> mev_index_;
  std::vector<VehicleState> sensed_;             // previous step, per actor (empty at step 0)
  std::vector<std::optional<Message>> inbox_;    // previous step's broadcasts, per actor
  std::vector<Track> hdv_track_, planned_track_, desired_track_;  // per actor, this step
  bool any_non_cooperative_ = false;  // IV.A: some MEV perceives every vehicle as an HDV
  std::vector<cost::Seen> seen_;        // per actor, as cooperative MEVs see it this step
  std::vector<cost::Seen> seen_alone_;  // per actor, as a non-cooperative MEV sees it
  std::vector<std::vector<Controls>> warm_planned_, warm_desired_;      // per MEV
  // Per worker, not per MEV (issue 14): a scratch holds running sums for every opponent
  // (total.hpp) and the lists hold every other vehicle (II.A), so one per MEV grew as
  // N^2; made in plan_one(), the lists are also made in parallel.
  struct Worker {
    PlannerScratch scratch;
    std::vector<cost::Opponent> planned_opp, desired_opp;
  };
  std::vector<Worker> workers_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<PlanResult> results_;
  std::vector<double> radius_;  // per actor: its rectangle's bounding circle (commit())
};

}  // namespace dvp::sim
