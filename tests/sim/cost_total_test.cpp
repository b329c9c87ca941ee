// total.cpp's shortcuts against the plain evaluation they stand in for: a candidate
// summed again only from its first changed block, and opponents culled by distance, must
// give the same bits as a fresh scratch and as visiting every opponent.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "dvp/record/scenario.hpp"
#include "test_util.hpp"
#include "total.hpp"

namespace dvp::sim::cost {
namespace {
using test::hdv_at;

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// A fresh scratch each time: no earlier candidate, every point predicted and summed.
double from_scratch(const CostContext& c, std::span<const Controls> blocks) {
  CostScratch s;
  begin(c, s);
  return total(c, blocks, s);
}

// The same tracks with unknown bounds: none can be culled (total.cpp's `everywhere`).
std::vector<Track> unbounded(std::vector<Track> tracks) {
  for (auto& t : tracks) {
    t.bounds = Bounds{};
    t.run_bounds = RunBounds{};
  }
  return tracks;
}

std::vector<Opponent> opponents_of(const std::vector<Track>& tracks, const Weights& w) {
  std::vector<Opponent> out;
  for (const auto& t : tracks) out.push_back({&t, w.overlap_hdv, w.collision_hdv});
  return out;
}

CostContext context_of(const VehicleState& start, double phase_s,
                       std::span<const Opponent> opponents) {
  return {start, phase_s, 4.0, 1.8, Prediction{}, Road{3, 2.5}, default_weights(), opponents};
}

// Opponents around a vehicle at 15 m/s in the middle lane: some it may hit, some it
// overlaps, some far ahead or behind.
std::vector<Track> traffic() {
  std::vector<Track> t;
  t.push_back(hdv_at({20, 3.75, 0, 0, 0, 0}));
  t.push_back(hdv_at({12, 1.25, 0, 12, 0, 0}));
  t.push_back(hdv_at({-6, 6.25, 0, 18, 0.5, 0}));
  t.push_back(hdv_at({30, 6.25, 0.05, 8, 0, 0.1}));
  t.push_back(hdv_at({250, 3.75, 0, 10, 0, 0}));
  t.push_back(hdv_at({-300, 1.25, 0, 30, 0, 0}));
  t.push_back(hdv_at({5, 3.75, 3.14159, 10, 0, 0}));
  return t;
}

TEST(CostTotal, IncrementalSumsEqualAFreshEvaluationForRandomChanges) {
  const auto tracks = traffic();
  const auto opp = opponents_of(tracks, default_weights());
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> jerk(-4.0, 4.0), yaw(-0.8, 0.8), unit(0.0, 1.0);
  // Phases that put block boundaries at different points of the horizon.
  for (const double phase : {0.0, 0.21, 0.49}) {
    const CostContext c = context_of({0, 3.75, 0, 15, 0, 0}, phase, opp);
    const auto n_blocks = static_cast<std::size_t>(c.prediction.blocks_touched(phase));
    std::vector<Controls> blocks(n_blocks), kept;
    CostScratch s;
    begin(c, s);
    for (int k = 0; k < 600; ++k) {
      kept = blocks;
      // Twiddle's one variable at a time, sometimes several, sometimes none, sometimes back.
      const double r = unit(rng);
      auto& b =
          blocks[static_cast<std::size_t>(unit(rng) * static_cast<double>(n_blocks)) % n_blocks];
      if (r < 0.4)
        b.jerk = jerk(rng);
      else if (r < 0.8)
        b.yaw_accel = yaw(rng);
      else if (r < 0.9)
        for (auto& all : blocks) all = {jerk(rng), yaw(rng)};
      const double incremental = total(c, blocks, s);
      ASSERT_EQ(bits(incremental), bits(from_scratch(c, blocks)))
          << "phase " << phase << " candidate " << k;
      if (unit(rng) < 0.3) blocks = kept;  // a failed step is undone
    }
  }
}

TEST(CostTotal, CulledOpponentsSumEqualsTheUnculledSum) {
  std::vector<Track> tracks = traffic();
  // A dense road around the vehicle and far from it, in both directions.
  for (int i = 0; i < 60; ++i) {
    tracks.push_back(hdv_at({-400.0 + 14.0 * i, 1.25 + 2.5 * (i % 3), 0, 5.0 + (i % 7), 0, 0}));
  }
  const auto loose = unbounded(tracks);
  const auto culled_opp = opponents_of(tracks, default_weights());
  const auto all_opp = opponents_of(loose, default_weights());
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> jerk(-4.0, 4.0), yaw(-0.8, 0.8);
  for (const VehicleState& start :
       {VehicleState{0, 3.75, 0, 15, 0, 0}, VehicleState{-120, 1.25, 0.1, 25, 1, 0}}) {
    const CostContext culled = context_of(start, 0.0, culled_opp),
                      all = context_of(start, 0.0, all_opp);
    CostScratch a, b;
    begin(culled, a);
    begin(all, b);
    for (int k = 0; k < 200; ++k) {
      const std::vector<Controls> blocks{
          {jerk(rng), yaw(rng)}, {jerk(rng), yaw(rng)}, {jerk(rng), yaw(rng)}};
      ASSERT_EQ(bits(total(culled, blocks, a)), bits(total(all, blocks, b))) << "candidate " << k;
    }
  }
}

// Cells shared by every MEV: opponents grouped by actor, found through the
// actors' cells, sum as with cells of their own.
TEST(CostTotal, SharedActorCellsSumAsTheOpponentsOwnCells) {
  std::vector<Track> tracks = traffic();
  for (int i = 0; i < 50; ++i)
    tracks.push_back(hdv_at({-300.0 + 13.0 * i, 1.25 + 2.5 * (i % 3), 0, 6.0 + (i % 5), 0, 0}));
  tracks.push_back(unbounded({hdv_at({40, 3.75, 0, 0, 0, 0})})[0]);
  const Weights w = default_weights();
  // Actor a has opponents 2a and 2a + 1 when a is odd (an MEV: planned and desired),
  // one when even (an HDV); the actor's box covers its opponents' tracks.
  std::vector<Opponent> opp;
  std::vector<int> first;
  std::vector<Bounds> boxes;
  Cells cells;
  for (std::size_t a = 0, t = 0; t < tracks.size(); ++a) {
    first.push_back(static_cast<int>(opp.size()));
    Bounds b = tracks[t].bounds;
    opp.push_back({&tracks[t++], w.overlap_hdv, w.collision_hdv});
    if (a % 2 == 1 && t < tracks.size()) {
      const Bounds& c = tracks[t].bounds;
      b = {std::min(b.x_min, c.x_min), std::max(b.x_max, c.x_max), std::min(b.y_min, c.y_min),
           std::max(b.y_max, c.y_max)};
      opp.push_back({&tracks[t++], w.overlap_planned, w.collision_mev});
    }
    boxes.push_back(b);
  }
  first.push_back(static_cast<int>(opp.size()));
  sort_into_cells(boxes, cells);
  for (const auto& t : tracks) {
    cells.widest_half_length_m = std::max(cells.widest_half_length_m, t.half_length_m);
    cells.widest_half_width_m = std::max(cells.widest_half_width_m, t.half_width_m);
  }
  std::mt19937 rng(140);
  std::uniform_real_distribution<double> jerk(-4.0, 4.0), yaw(-0.8, 0.8);
  for (const VehicleState& start :
       {VehicleState{0, 3.75, 0, 15, 0, 0}, VehicleState{-150, 1.25, 0.1, 12, 1, 0}}) {
    const CostContext own = context_of(start, 0.0, opp);
    CostContext shared = own;
    shared.cells = &cells;
    shared.first = first;
    CostScratch a, b;
    begin(own, a);
    begin(shared, b);
    for (int k = 0; k < 300; ++k) {
      const std::vector<Controls> blocks{
          {jerk(rng), yaw(rng)}, {jerk(rng), yaw(rng)}, {jerk(rng), yaw(rng)}};
      ASSERT_EQ(bits(total(own, blocks, a)), bits(total(shared, blocks, b))) << "candidate " << k;
      if (k % 50 == 49) {  // a new optimisation on the same scratches
        begin(own, a);
        begin(shared, b);
      }
    }
  }
}

// Twiddle's bound: below it a candidate's cost is exact, at or above it any
// value >= bound will do; and a candidate stopped early leaves nothing wrong behind for
// the next ones.
TEST(CostTotal, ABoundStopsOnlyCandidatesThatCannotBeatIt) {
  std::vector<Track> tracks = traffic();
  for (int i = 0; i < 40; ++i)
    tracks.push_back(hdv_at({-60.0 + 4.0 * i, 1.25 + 2.5 * (i % 3), 0, 14.0, 0, 0}));
  const auto opp = opponents_of(tracks, default_weights());
  const CostContext c = context_of({0, 3.75, 0, 15, 0, 0}, 0.21, opp);
  const auto n_blocks = static_cast<std::size_t>(c.prediction.blocks_touched(0.21));
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> jerk(-4.0, 4.0), yaw(-0.8, 0.8), unit(0.0, 1.0);
  std::vector<Controls> blocks(n_blocks);
  CostScratch s;
  begin(c, s);
  int stopped = 0, exact = 0;
  for (int k = 0; k < 800; ++k) {
    auto& b =
        blocks[static_cast<std::size_t>(unit(rng) * static_cast<double>(n_blocks)) % n_blocks];
    (unit(rng) < 0.5 ? b.jerk : b.yaw_accel) = unit(rng) < 0.5 ? jerk(rng) : yaw(rng);
    const double fresh = from_scratch(c, blocks);
    // Bounds below, at and above the true cost, and none.
    const double r = unit(rng);
    const double bound = r < 0.3   ? fresh * unit(rng)
                         : r < 0.4 ? fresh
                         : r < 0.8 ? fresh * (1 + unit(rng))
                                   : std::numeric_limits<double>::infinity();
    const double got = total(c, blocks, s, bound);
    if (fresh < bound) {
      ASSERT_EQ(bits(got), bits(fresh)) << "candidate " << k;
      ++exact;
    } else {
      ASSERT_GE(got, bound) << "candidate " << k;
      stopped += bits(got) != bits(fresh);
    }
  }
  // Both kinds happened, and some candidates really were cut short.
  EXPECT_GT(exact, 200);
  EXPECT_GT(stopped, 50);
}

// The cull across the road by the rectangles' extent (Track::max_abs_sin): a vehicle in
// the next lane, turned or not, is culled only where its sum is exactly what visiting it gives.
TEST(CostTotal, NextLaneCullSumsTheSameAsVisitingForAnyHeading) {
  const Weights w = default_weights();
  const VehicleState start{0, 0, 0, 12, 0, 0};
  const std::vector<Controls> straight(3), turning{{0, 0.6}, {0, -0.6}, {0, 0}};
  int contributes = 0, free = 0;
  for (const double heading : {0.0, 0.05, 0.3, 1.0, 1.5707963267948966}) {
    for (double y = 1.0; y < 6.0; y += 0.0137) {
      Track t;
      predict_hdv({0.5, y, heading, 12, 0, 0}, 0.0, Prediction{}, t);
      t.half_length_m = 2.0;
      t.half_width_m = 0.9;
      const std::vector<Track> tracks{t}, loose = unbounded(tracks);
      // Collision only: III.A's lateral limit would hide the extent cull.
      const std::vector<Opponent> culled_opp{{&tracks[0], 0.0, w.collision_hdv}};
      const std::vector<Opponent> all_opp{{&loose[0], 0.0, w.collision_hdv}};
      for (const auto& blocks : {straight, turning}) {
        const double culled = from_scratch(context_of(start, 0.0, culled_opp), blocks);
        const double all = from_scratch(context_of(start, 0.0, all_opp), blocks);
        ASSERT_EQ(bits(culled), bits(all)) << "heading " << heading << " y " << y;
        (all > from_scratch(context_of(start, 0.0, {}), blocks) ? contributes : free) += 1;
      }
    }
  }
  EXPECT_GT(contributes, 50);
  EXPECT_GT(free, 50);
}

// Crossing traffic (the run-by-run cull, Track::run_bounds): an opponent crossing
// the road ahead has a box that overlaps the candidate's over the horizon, but where it
// crosses the candidate's lane it is often far ahead of or behind where the candidate is
// at that time. Culled run by run, the sum keeps its bits.
TEST(CostTotal, RunCullSumsTheSameAsVisitingForCrossingTraffic) {
  const Weights w = default_weights();
  const VehicleState start{0, 0, 0, 12, 0, 0};
  const std::vector<Controls> straight(3), turning{{0, 0.6}, {0, -0.6}, {0, 0}};
  int contributes = 0, free = 0;
  for (const double speed : {8.0, 12.0, 16.0}) {
    for (const double side : {1.0, -1.0}) {
      for (double x = -18.0; x < 38.0; x += 0.37) {
        Track t;
        predict_hdv({x, 8.0 * side, -side * 1.5707963267948966, speed, 0, 0}, 0.0, Prediction{}, t);
        t.half_length_m = 2.0;
        t.half_width_m = 0.9;
        const std::vector<Track> tracks{t}, loose = unbounded(tracks);
        const std::vector<Opponent> culled_opp{{&tracks[0], w.overlap_hdv, w.collision_hdv}};
        const std::vector<Opponent> all_opp{{&loose[0], w.overlap_hdv, w.collision_hdv}};
        for (const auto& blocks : {straight, turning}) {
          const double culled = from_scratch(context_of(start, 0.0, culled_opp), blocks);
          const double all = from_scratch(context_of(start, 0.0, all_opp), blocks);
          ASSERT_EQ(bits(culled), bits(all)) << "speed " << speed << " side " << side << " x " << x;
          (all > from_scratch(context_of(start, 0.0, {}), blocks) ? contributes : free) += 1;
        }
      }
    }
  }
  EXPECT_GT(contributes, 100);
  EXPECT_GT(free, 100);
}

// The runs' union is the whole box, bit for bit, for any count of points (fewer than
// kRuns too) and with a point that is not finite; each run's box holds its points.
TEST(CostTotal, RunBoundsUniteToTheWholeBounds) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(-100.0, 100.0);
  auto same = [](const Bounds& a, const Bounds& b) {
    return bits(a.x_min) == bits(b.x_min) && bits(a.x_max) == bits(b.x_max) &&
           bits(a.y_min) == bits(b.y_min) && bits(a.y_max) == bits(b.y_max);
  };
  for (std::size_t n = 0; n < 30; ++n) {
    for (const bool with_nan : {false, true}) {
      std::vector<double> x(n), y(n);
      for (std::size_t i = 0; i < n; ++i) x[i] = coordinate(rng), y[i] = coordinate(rng);
      if (with_nan && n > 0) y[n / 2] = std::numeric_limits<double>::quiet_NaN();
      auto x_of = [&](std::size_t i) { return x[i]; };
      auto y_of = [&](std::size_t i) { return y[i]; };
      RunBounds runs;
      EXPECT_TRUE(same(run_bounds_of(n, x_of, y_of, runs), bounds_of(n, x_of, y_of)))
          << n << " " << with_nan;
      for (std::size_t k = 0; k < kRuns && !with_nan; ++k) {
        for (std::size_t i = run_begin(n, k); i < run_begin(n, k + 1); ++i) {
          EXPECT_TRUE(runs[k].x_min <= x[i] && x[i] <= runs[k].x_max && runs[k].y_min <= y[i] &&
                      y[i] <= runs[k].y_max);
        }
      }
    }
  }
}

// Held at one place but with a velocity (eq. (2) needs one to be non-zero): the
// distances to a vehicle standing at the origin are exact at every point.
Track held_at(const VehicleState& s) {
  Track t;
  t.points.assign(static_cast<std::size_t>(Prediction{}.points), track_point(s));
  bound_track(t);
  t.half_length_m = 2.0;
  t.half_width_m = 0.9;
  return t;
}

// Standing still at the origin, so every point is there.
struct EdgeCase {
  VehicleState opponent;
  double overlap_weight;
  double collision_weight;
  bool contributes;
};

class CostTotalReach : public ::testing::TestWithParam<EdgeCase> {};

TEST_P(CostTotalReach, OpponentJustInsideOrOutsideTheReachSumsTheSame) {
  const EdgeCase e = GetParam();
  const std::vector<Track> tracks{held_at(e.opponent)}, loose = unbounded(tracks);
  const std::vector<Opponent> culled_opp{{&tracks[0], e.overlap_weight, e.collision_weight}};
  const std::vector<Opponent> all_opp{{&loose[0], e.overlap_weight, e.collision_weight}};
  const VehicleState start{0, 0, 0, 0, 0, 0};
  const std::vector<Controls> still(3);
  const double alone = from_scratch(context_of(start, 0.0, {}), still);
  const double culled = from_scratch(context_of(start, 0.0, culled_opp), still);
  const double all = from_scratch(context_of(start, 0.0, all_opp), still);
  EXPECT_EQ(bits(culled), bits(all));
  // The case is where it is meant to be: on the contributing side or not.
  EXPECT_EQ(all > alone, e.contributes) << all << " vs " << alone;
}

const Weights kW = default_weights();
const double kMaxD = kW.overlap_max_distance_m;
const double kInf = std::numeric_limits<double>::infinity();
// Aligned 4 x 1.8 m boxes grown by the tolerance touch at these centre distances.
const double kTouch = 4.0 + kW.collision_tolerance_m;
const double kBeside = 1.8 + kW.collision_tolerance_m;

INSTANTIATE_TEST_SUITE_P(
    Edges, CostTotalReach,
    ::testing::Values(
        // III.A: counted up to max_distance inclusive, along x and along a diagonal.
        EdgeCase{{kMaxD, 0, 0, 5, 0, 0}, kW.overlap_hdv, 0.0, true},
        EdgeCase{{std::nextafter(kMaxD, kInf), 0, 0, 5, 0, 0}, kW.overlap_hdv, 0.0, false},
        EdgeCase{{-kMaxD, 0, 0, 5, 0, 0}, kW.overlap_hdv, 0.0, true},
        EdgeCase{{kMaxD + 5e-4, 0, 0, 5, 0, 0}, kW.overlap_hdv, 0.0, false},
        EdgeCase{{kMaxD + 2e-3, 0, 0, 5, 0, 0}, kW.overlap_hdv, 0.0, false},
        EdgeCase{{std::sqrt(kMaxD * kMaxD - 1.0), 1.0, 0, 0, 0, 0}, kW.overlap_hdv, 0.0, true},
        // III.A's lateral limit.
        EdgeCase{{0, kW.overlap_max_lateral_m, 0, 0, 0, 0}, kW.overlap_hdv, 0.0, true},
        EdgeCase{{0, std::nextafter(kW.overlap_max_lateral_m, kInf), 0, 0, 0, 0},
                 kW.overlap_hdv,
                 0.0,
                 false},
        // III.B alone: the grown rectangles overlap by a hair, or miss by one.
        EdgeCase{{std::nextafter(kTouch, 0.0), 0, 0, 5, 0, 0}, 0.0, kW.collision_hdv, true},
        EdgeCase{{-std::nextafter(kTouch, 0.0), 0, 0, 5, 0, 0}, 0.0, kW.collision_hdv, true},
        EdgeCase{{kTouch + 1e-6, 0, 0, 5, 0, 0}, 0.0, kW.collision_hdv, false},
        EdgeCase{{0, std::nextafter(kBeside, 0.0), 0, 5, 0, 0}, 0.0, kW.collision_hdv, true},
        EdgeCase{{0, -kBeside - 1e-6, 0, 5, 0, 0}, 0.0, kW.collision_hdv, false}));

}  // namespace
}  // namespace dvp::sim::cost
