#pragma once
// The full cost of one candidate (paper III: "an arithmetic sum of the components").
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "cells.hpp"
#include "terms.hpp"

namespace dvp::sim::cost {

// Another actor's trajectory with the weights this planner gives it: HDVs
// (overlap_hdv, collision_hdv), other MEVs' planned trajectories (overlap_planned,
// collision_mev) or their desired ones (overlap_desired and collision_desired, times
// the sender's importance K, III.C).
struct Opponent {
  const Track* track = nullptr;
  double overlap_weight = 0.0;
  double collision_weight = 0.0;
  // What the track is (the safe default tells them apart): another MEV's desired
  // trajectory is what it would like to do, not what it will do.
  enum class Source : unsigned char { kHdv, kPlanned, kDesired } source = Source::kHdv;
};

struct CostContext {
  VehicleState start;
  double phase_s = 0.0;  // time into the current control period (Prediction::block_of)
  double length_m = 4.0;
  double width_m = 1.8;
  Prediction prediction;
  Road road;
  Weights weights;
  std::span<const Opponent> opponents;
  // III.F extended (speed_deficit.cpp): the speed this vehicle keeps when its way is
  // free, its speed at the start of the run (eq. (7)'s v_initial).
  double cruise_mps = 0.0;
  // IV.C.2's stickiness: the vehicle's own previous trajectory of this mode on this
  // plan's time grid (none at step 0), and its weight.
  const Track* previous = nullptr;
  double stickiness = 0.0;
  // The actors' tracks sorted into cells once per step and shared by every
  // MEV, entry j standing for opponents[first[j]..first[j+1]) (in the opponents' order).
  // None: begin() sorts the opponents themselves.
  const Cells* cells = nullptr;
  std::span<const int> first{};
};

// What one optimisation keeps between candidates (docs/design.md#exact-shortcuts-in-the-cost),
// reused without allocating once sized:
// - the last candidate's blocks, points and every running sum after each point: Twiddle
//   changes one control block at a time (II.B, II.D), so the next candidate is predicted
//   and summed again only from that block's first point, bit for bit as from the start;
// - the opponents indexed by cells along the road, so a candidate visits only those
//   whose tracks come near it. One whose track's box is farther from the candidate's
//   points than III.A's max distance or max lateral offset and III.B's rectangles can
//   reach contributes exactly 0.0 and is skipped: the sum is never -0.0 (weights are
//   >= 0), so adding +0.0 would have changed nothing.
struct CostScratch {
  std::vector<Controls> blocks;  // the last candidate (empty: none yet)
  std::vector<TrajectoryPoint> points;
  std::vector<int> point_block;  // Prediction::block_of each point, for the context
  std::vector<OwnSums> own;      // after each point
  std::vector<PairSums> pairs;   // opponent o's after point i at o * points + i
  std::vector<int> hits;         // per opponent
  // Per opponent: eq. (2) at its hit. A hit kept from the opponent's last sums is at a
  // point that did not change since, so its severity is kept too (hypot is not cheap).
  std::vector<double> severity;
  // Per opponent: the candidate its sums are of (candidates are numbered across
  // optimisations, so one of an earlier optimisation is older than first_candidate).
  std::vector<std::uint64_t> stamp;
  std::uint64_t candidate = 0, first_candidate = 0;
  // Per candidate of this optimisation: the first point that differs from the one
  // before. An opponent last summed for candidate k keeps its sums before the least of
  // these since k: an opponent skipped (culled, or past a stop at the bound) is not
  // summed from the start again when it is next visited.
  std::vector<std::uint32_t> changed_from;
  // Per opponent, made when a candidate first comes near it (prepared[q] == generation):
  // pair geometry and culling distances, along x (margin included), across the road for
  // III.A, and for III.B its bounding circles' reach and its rectangle's half extent
  // across the road (Track::max_abs_sin); 0 where the term's weight is.
  std::uint32_t generation = 0;
  std::vector<std::uint32_t> prepared;
  std::vector<PairGeometry> geometry;
  std::vector<double> reach_x, lateral_y, circle_y, extent_y;
  LaneCentres lanes;                                       // the context's road's (III.G)
  double own_half_length_m = 0.0, own_half_width_m = 0.0;  // inflated (III.B)
  double max_reach_x = 0.0;                                // at least every opponent's reach_x
  Cells own_cells;                   // the opponents', when the context has none
  std::vector<Bounds> boxes;         // their bounds, to sort them
  std::vector<std::uint64_t> marks;  // one bit per cell entry
  // The opponents a candidate inside `window` may have to sum, in order (near_opponents).
  Bounds window;
  std::vector<int> near;
};

// Readies `scratch` for the candidates of one optimisation under `context`.
void begin(const CostContext& context, CostScratch& scratch);

// Predicts the candidate into scratch.points and sums every term (begin() first).
// Every term is >= 0 (weights are, limits.hpp), and a sum of non-negative doubles never
// falls as terms are added, so once the sum reaches `bound` the candidate cannot cost
// less: the sum so far (>= bound) is returned without the remaining opponents. Below
// `bound` (always, with the default) the result is the full sum, bit for bit.
double total(const CostContext& context, std::span<const Controls> blocks, CostScratch& scratch,
             double bound = std::numeric_limits<double>::infinity());

}  // namespace dvp::sim::cost
