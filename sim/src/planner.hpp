#pragma once
// One MEV's update (II.A): optimise the *planned* trajectory (every cost term) and the
// *desired* one (the same without other MEVs' planned trajectories), each with Twiddle
// run twice, steering hint left then right, keeping the cheaper (II.B); then the
// importance K (III.C) to broadcast with them.
#include <cstdint>
#include <span>
#include <vector>

#include "cost/total.hpp"
#include "cost_memo.hpp"
#include "dvp/record/planner_settings.hpp"
#include "record_names.hpp"
#include "starts.hpp"
#include "twiddle.hpp"

namespace dvp::sim {

struct PlanInput {
  VehicleSpec spec;
  VehicleState state;
  double phase_s = 0.0;  // time into the current control period; warm starts are aligned to it
  Prediction prediction;
  Road road;
  Weights weights;
  std::span<const cost::Opponent> planned_opponents;  // HDVs, others' planned and desired
  std::span<const cost::Opponent> desired_opponents;  // HDVs and others' desired
  // Where Twiddle starts: the previous step's solutions (zeros at step 0). Not the
  // paper's statement (it is silent); without it the closed loop does not persist in a
  // manoeuvre (docs/paper.md#design-choices-the-paper-leaves-open).
  std::span<const Controls> warm_planned;
  std::span<const Controls> warm_desired;
  // IV.A non-cooperative MEV: one optimisation; its desired trajectory is its planned one
  // (importance 0: it asks nobody to make way).
  bool desired_is_planned = false;
  double cruise_mps = 0.0;  // its speed at the start of the run (cost::CostContext::cruise_mps)
  // IV.C.2's remedies, used only when their settings are on: this vehicle's
  // own previous planned and desired trajectories on this plan's time grid (stickiness;
  // none at step 0), and the key of this update's noise draws (the scenario's seed, the
  // step and the vehicle, folded by the caller).
  const Track* previous_planned = nullptr;
  const Track* previous_desired = nullptr;
  std::uint64_t noise_key = 0;
  // Optional: every actor's tracks sorted into cells this step, and where each
  // actor's opponents start in the two lists (cost::CostContext::cells, first).
  const cost::Cells* cells = nullptr;
  std::span<const int> first_planned{}, first_desired{};
};

struct Plan {
  std::vector<Controls> controls;  // one per control block
  double cost = 0.0;
};

struct PlanResult {
  Plan planned;
  Plan desired;
  double importance = 0.0;
  int evaluations = 0;
};

// Scratch reused between updates so the hot loop does not allocate. Results do not
// depend on what it held before (any worker's scratch may plan any MEV).
struct PlannerScratch {
  cost::CostScratch cost;
  CostMemo memo;  // this optimisation's candidates' costs
  std::vector<Controls> blocks;
  std::vector<double> x, steps;                // Twiddle's variables (II.B), in optimiser units
  std::vector<Controls> brake;                 // brake_straight's start
  std::vector<Controls> noisy;                 // the noised start (IV.C.2)
  Starts starts;                               // manoeuvre_starts
  std::vector<TrajectoryPoint> points;         // manoeuvre_starts' predictions
  std::vector<TrajectoryPoint> checked, tail;  // the trajectories apply_safe_default checks
  std::vector<Controls> brake_tail;            // and the braking after a plan's first points
};

// The cost context of one mode's optimisation of `input` (the desired one's opponents and
// previous trajectory when `desired`).
cost::CostContext planning_context(const PlanInput& input, const PlannerSettings& settings,
                                   bool desired);

PlanResult plan_update(const PlanInput& input, const PlannerSettings& settings,
                       PlannerScratch& scratch);

// Optimises one trajectory (either mode), both steering hints, from the cheaper of
// `warm` (this mode's previous solution) and `other_warm` (the other mode's).
// `noise_key` seeds the start's noise (settings.noise; 0 = none).
Plan optimise(const cost::CostContext& context, std::span<const Controls> warm,
              std::span<const Controls> other_warm, const PlannerSettings& settings,
              std::uint64_t noise_key, PlannerScratch& scratch, int& evaluations);

// IV.C.2's stochastic noise: `start` moved by a uniform draw in
// [-settings.noise, +settings.noise] optimiser units per variable, one draw per (key,
// block, variable).
void add_noise(std::span<const Controls> start, const PlannerSettings& settings, std::uint64_t key,
               std::vector<Controls>& out);

}  // namespace dvp::sim
