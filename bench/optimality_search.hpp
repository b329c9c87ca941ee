#pragma once
// The search behind the optimality-gap benchmark (bench/optimality_gap.cpp): on one
// planning state, how far the planner's Twiddle (II.B) ends from the best cost a much
// larger search finds, under the very cost it minimised (cost::total with the context
// plan_update builds, III).
//
// The reference search evaluates
//   - the planner's own answer (its cost recomputed here: the check that the context is
//     plan_update's, bit for bit);
//   - structured candidates: holding the controls, the warm starts, braking straight at
//     several decelerations, and brake-and-swerve into each adjacent lane;
//   - uniformly drawn control sequences (each block's jerk and yaw acceleration), keyed
//     draws of splitmix64, so the result depends on the seed and the state only;
// then runs Twiddle with the planner's options, both steering hints, from the best
// random draws, the best of each chunk of draws, the best structured candidates and the
// planner's answer. The cheapest of all is the reference.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cost/total.hpp"
#include "dvp/base/splitmix.hpp"
#include "planner.hpp"

namespace dvp::bench {

// A planning state exactly as the closed loop hands it to plan_update
// (Simulation::plan_input), copied so that it outlives the simulation's next step: every
// track, opponent list, cell index, previous trajectory and warm start is owned here,
// and input() points into them. Neither copied nor moved (input() holds pointers).
class PlanningState {
 public:
  explicit PlanningState(const sim::PlanInput& in);
  PlanningState(const PlanningState&) = delete;
  PlanningState& operator=(const PlanningState&) = delete;
  const sim::PlanInput& input() const { return input_; }

 private:
  std::vector<sim::Track> tracks_;
  std::vector<sim::cost::Opponent> planned_, desired_;
  std::vector<record::Controls> warm_planned_, warm_desired_;
  std::optional<sim::Track> previous_planned_, previous_desired_;
  std::optional<sim::cost::Cells> cells_;
  std::vector<int> first_planned_, first_desired_;
  sim::PlanInput input_;
};

enum class PlanMode { kPlanned, kDesired };
const char* to_string(PlanMode m);

// The context plan_update (planner.cpp) optimises `mode` under: planned with the planned
// opponents, desired with the desired ones; stickiness and this mode's previous track;
// the shared cells and this mode's entry offsets.
sim::cost::CostContext context_for(const sim::PlanInput& in,
                                   const record::PlannerSettings& settings, PlanMode mode);

// The half-widths of the uniform draws, per control block, in optimiser units
// (PlannerSettings::jerk_unit, yaw_accel_unit): block b's jerk is drawn in
// [-jerk[b], +jerk[b]] units, its yaw acceleration in [-yaw[b], +yaw[b]].
struct ControlRange {
  std::vector<double> jerk, yaw;
};

// At least what reaches every acceleration III.I allows from any other within one whole
// control period (kJerkFloorUnits, 24 m/s^3 with the shipped jerk_unit) and a yaw rate of
// 1.1 rad/s within one period (kYawFloorUnits, 2 rad/s^2), far beyond a lane change's;
// block 0 (the rest of the current period, as short as one prediction step) by as much
// more as it is shorter. Block b also covers `cover_jerk[b]` and `cover_yaw[b]` (in
// units; missing entries cover nothing): the benchmark passes 1.25 x the largest |value|
// the planner reached at that block over all states, so the draws span what Twiddle
// reaches.
inline constexpr double kJerkFloorUnits = 6.0;
inline constexpr double kYawFloorUnits = 4.0;
ControlRange control_range(const sim::cost::CostContext& context,
                           std::span<const double> cover_jerk = {},
                           std::span<const double> cover_yaw = {});

// One uniform draw of every block's controls within `range` (out is resized to its blocks).
void random_controls(dvp::SplitMix64& rng, const ControlRange& range,
                     const record::PlannerSettings& settings, std::vector<record::Controls>& out);

// Braking straight (planner.hpp's brake_straight) at each deceleration.
inline constexpr double kBrakeDecels[] = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0};
// Brake-and-swerve: these decelerations ...
inline constexpr double kSwerveDecels[] = {0.0, 2.0, 4.0, 7.0, 10.0};
// ... times these scales of the yaw acceleration that puts the last prediction point on
// the adjacent lane's centre.
inline constexpr double kSwerveScales[] = {0.6, 1.0, 1.5};

// The braking-straight control blocks at `decel`, plus `amplitude` (rad/s^2) times
// `shape[b]` on block b's yaw acceleration (shape entries past its end are 0).
void brake_and_swerve(const sim::cost::CostContext& context, double decel,
                      std::span<const double> shape, double amplitude,
                      std::vector<record::Controls>& out);

// The amplitude for brake_and_swerve whose last prediction point is nearest `target_y`
// (bisection; |amplitude| at most `most`).
double swerve_amplitude(const sim::cost::CostContext& context, double decel,
                        std::span<const double> shape, double target_y, double most);

// The structured candidates for `context`: holding the controls (all zero), braking
// straight at kBrakeDecels, and for each lane next to the one the vehicle is in, each
// swerve shape, kSwerveDecels and kSwerveScales.
std::vector<std::vector<record::Controls>> structured_candidates(
    const sim::cost::CostContext& context);

struct SearchOptions {
  long random = 100000;         // uniform draws
  int random_restarts = 20;     // Twiddle from the best this many of them
  long chunk = 5000;            // and from the best of each run of this many draws
  int structured_restarts = 5;  // and from the best this many structured candidates
  std::uint64_t key = 0;        // the draws' key (the benchmark folds seed, state and mode)
};

// Where the reference came from.
enum class Origin {
  kPlanner,
  kPlannerTwiddle,
  kStructured,
  kStructuredTwiddle,
  kRandom,
  kRandomTwiddle
};
const char* to_string(Origin o);

struct SearchResult {
  double cost = 0.0;  // the reference: the least cost found
  std::vector<record::Controls> controls;
  Origin origin = Origin::kPlanner;
  double planner_cost = 0.0;      // the planner's answer's cost under `context`, recomputed
  double best_random = 0.0;       // the best uniform draw's cost, before Twiddle
  double planner_twiddled = 0.0;  // Twiddle from the planner's answer (both hints): its best
  long evaluations = 0;
};

// The reference search on `context` (see the top of this file). `planner_answer` is the
// planner's control blocks for this mode; `extra_starts` (the warm starts, say) are
// evaluated with the structured candidates. Never worse than the planner's answer, which
// it includes.
SearchResult reference_search(const sim::cost::CostContext& context,
                              const record::PlannerSettings& settings,
                              std::span<const record::Controls> planner_answer,
                              std::span<const std::vector<record::Controls>> extra_starts,
                              const ControlRange& range, const SearchOptions& options,
                              sim::cost::CostScratch& scratch);

// Twiddle as optimise() runs it (planner.cpp): the planner's options, first steps of 1
// unit, steering step `steer` (+1 left, -1 right), from `start`. Returns the cost; the
// solution into `out`.
double twiddle_from(const sim::cost::CostContext& context, const record::PlannerSettings& settings,
                    std::span<const record::Controls> start, double steer,
                    sim::cost::CostScratch& scratch, std::vector<record::Controls>& out,
                    long& evaluations);

// The gap: planner / reference, or (planner + 1) / (reference + 1) where the reference
// is below kShiftBelow (a cost that small is noise next to one unit of cost: a free road's
// lane keeping and jerk).
inline constexpr double kShiftBelow = 1.0;
inline bool shifted_ratio(double reference) { return !(reference >= kShiftBelow); }
inline double gap_ratio(double planner, double reference) {
  return shifted_ratio(reference) ? (planner + 1.0) / (reference + 1.0) : planner / reference;
}

// The q-quantile (0..1) of `v` by linear interpolation between order statistics; NaN
// when empty.
double quantile(std::vector<double> v, double q);

}  // namespace dvp::bench
