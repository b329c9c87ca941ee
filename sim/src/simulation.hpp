#pragma once
// The closed loop as explicit phases (II.E; RVO2's doStep): prepare() builds what every
// MEV can know of the previous step (sensed HDVs, the messages broadcast then); plan()
// runs every MEV's update from that frozen view and makes its message; record() files
// the step's record and the messages; commit() applies all commands at once and
// resolves collisions.
// simulate() drives it; the benchmark times plan_one() on a mid-run snapshot.
#include <memory>
#include <optional>
#include <vector>

#include "cost/opponents.hpp"
#include "dvp/base/worker_pool.hpp"
#include "dvp/record/record.hpp"
#include "planner.hpp"
#include "record_names.hpp"

namespace dvp::sim {

// Whether the V2V link lost the broadcast `sender` (an actor index) made at step
// `sent` on its way to `receiver`: one draw per triple from the scenario's seed, so it
// does not depend on threads or on which receivers exist.
bool v2v_lost(const V2v& link, std::uint64_t seed, int sent, std::size_t sender,
              std::size_t receiver);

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
  // What plan_one() gives the planner for MEV m (not halted), its opponent lists held by
  // worker `worker` until that worker plans again.
  PlanInput plan_input(std::size_t m, int worker = 0);
  // MEV m's message and records of this step from its result (plan() makes both in
  // parallel, so only what every MEV shares is left to record()).
  void make_message(std::size_t m, int worker);
  const PlanResult& result(std::size_t m) const { return results_[m]; }
  StepRecord record();
  void commit(std::vector<CollisionRecord>& collisions);
  // After prepare(): the step of the broadcast from `actor` that MEV `m` uses this step;
  // none when it has no fresh one (I.B, II.E; the link's faults) and perceives `actor` as
  // an HDV, or `actor` broadcasts nothing.
  std::optional<int> heard_from(std::size_t m, std::size_t actor) const;

 private:
  struct Actor {
    VehicleSpec spec;
    VehicleState state;
    bool collided = false;
  };
  // What an MEV broadcast: its states at t_b + j dt, j = 0..n (j = 0: when it planned).
  struct Message {
    int sent_step = -1;
    std::vector<VehicleState> planned;
    std::vector<VehicleState> desired;
    double importance = 0.0;
  };
  // A sender's message as some receivers hold it under V2V loss, on their time grid.
  struct Heard {
    int sent_step = -1;
    Track planned, desired;
  };

  // The broadcast `sender` made at step `sent`, if it is still kept (and was made).
  const Message* message(std::size_t sender, int sent) const;
  // The tracks of the messages receivers use this step, and how each sees each actor.
  void prepare_shared_view(int sent);
  void prepare_lossy_view(int sent);
  void seen_by(std::size_t m, std::vector<cost::Seen>& out) const;
  int sensed_lane(std::size_t actor) const;  // II.F: where it was one step ago

  const Scenario& sc_;
  int step_ = 0;
  double phase_s_ = 0.0;
  std::vector<Actor> actors_;
  std::vector<std::size_t> mev_index_;
  std::vector<VehicleState> sensed_;  // previous step, per actor (empty at step 0)
  // Broadcasts of the last timeout_steps + 1 steps: slot sent % size, per actor (II.E;
  // the paper's link reads only the previous step's).
  std::vector<std::vector<std::optional<Message>>> history_;
  std::vector<Track> hdv_track_, planned_track_, desired_track_;  // per actor, this step
  bool any_non_cooperative_ = false;  // IV.A: some MEV perceives every vehicle as an HDV
  // Under V2V loss receivers differ: per MEV, the step of the newest message it holds
  // from each actor (-1: none); per actor, the tracks of the messages in use.
  std::vector<std::vector<int>> received_;
  std::vector<std::vector<Heard>> heard_;
  // Stickiness (IV.C.2): per MEV, what it planned last step and its tracks on this
  // step's grid.
  std::vector<Message> own_last_;
  std::vector<Track> own_planned_track_, own_desired_track_;
  std::vector<cost::Seen> seen_;        // per actor, as cooperative MEVs see it this step
  std::vector<cost::Seen> seen_alone_;  // per actor, as a non-cooperative MEV sees it
  // The tracks of seen_ and of seen_alone_ sorted into cells once per step,
  // shared by every MEV's optimisations (not under V2V loss, where receivers differ).
  cost::Cells cells_, cells_alone_;
  std::vector<Bounds> boxes_;
  void sort_into_cells(const std::vector<cost::Seen>& seen, cost::Cells& out);
  std::vector<std::vector<Controls>> warm_planned_, warm_desired_;  // per MEV
  // Per worker, not per MEV: a scratch holds running sums for every opponent
  // (total.hpp) and the lists hold every other vehicle (II.A), so one per MEV grew as
  // N^2; made in plan_one(), the lists are also made in parallel.
  struct Worker {
    PlannerScratch scratch;
    std::vector<cost::Opponent> planned_opp, desired_opp;
    std::vector<cost::Seen> seen;                   // under V2V loss: what this worker's MEV knows
    std::vector<int> first_planned, first_desired;  // where each actor's opponents start
    std::vector<TrajectoryPoint> points;            // make_message()'s predictions
  };
  std::vector<Worker> workers_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<PlanResult> results_;
  // Per MEV: this step's message and records, made from results_ in plan().
  struct Made {
    Message message;
    TrajectoryRecord planned, desired;
  };
  std::vector<Made> made_;
  std::vector<double> radius_;  // per actor: its rectangle's bounding circle (commit())
};

}  // namespace dvp::sim
