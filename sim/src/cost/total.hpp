#pragma once
// The full cost of one candidate (paper III: "an arithmetic sum of the components").
#include <cstdint>
#include <span>
#include <vector>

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
  // What the track is (issue 16's safe default tells them apart): another MEV's desired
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
  // Issue 17's stickiness: the vehicle's own previous trajectory of this mode on this
  // plan's time grid (none at step 0), and its weight.
  const Track* previous = nullptr;
  double stickiness = 0.0;
};

// What one optimisation keeps between candidates (issue 14), reused without allocating
// once sized:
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
  std::vector<std::uint64_t> stamp;  // per opponent: the candidate its sums are of
  std::uint64_t candidate = 0;
  std::vector<PairGeometry> geometry;  // per opponent
  std::vector<double> reach_x, reach_y;  // per opponent: culling distances, margin included
  // Cells of `cell_m` along x from `x0`: the opponents whose track's box meets each
  // (cell c's are items[start[c]..start[c+1])); `everywhere` holds those with no finite box.
  double x0 = 0.0, cell_m = 1.0, max_reach_x = 0.0;
  std::vector<int> start, items, everywhere, cursor;
  std::vector<std::uint64_t> marks;  // one bit per opponent
};

// Readies `scratch` for the candidates of one optimisation under `context`.
void begin(const CostContext& context, CostScratch& scratch);

// Predicts the candidate into scratch.points and sums every term (begin() first).
double total(const CostContext& context, std::span<const Controls> blocks, CostScratch& scratch);

}  // namespace dvp::sim::cost
