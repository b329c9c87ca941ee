// CostMemo: a kept cost is given again only where it decides as a new sum
// would, and a candidate is the same only bit for bit.
#include "cost_memo.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

#include "planner.hpp"
#include "test_util.hpp"

namespace dvp::sim {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

// keep() where find() found them, as the planner does.
void keep(CostMemo& memo, const std::vector<Controls>& blocks, double cost, double bound) {
  memo.keep(memo.find(blocks, bound), blocks, cost, bound);
}

const double* find(CostMemo& memo, const std::vector<Controls>& blocks, double bound) {
  return memo.find(blocks, bound).cost;
}

TEST(CostMemo, AFullSumIsGivenUnderAnyBound) {
  CostMemo memo;
  const std::vector<Controls> blocks{{1.0, 0.5}, {-0.5, 0.0}};
  EXPECT_EQ(find(memo, blocks, kNone), nullptr);
  keep(memo, blocks, 5.0, kNone);
  for (const double bound : {1.0, 5.0, 7.0, kNone}) {
    const double* got = find(memo, blocks, bound);
    ASSERT_NE(got, nullptr) << bound;
    EXPECT_EQ(*got, 5.0);
  }
}

TEST(CostMemo, AStoppedSumIsGivenOnlyWhereItStillDecides) {
  CostMemo memo;
  const std::vector<Controls> blocks{{1.0, 0.5}, {-0.5, 0.0}};
  keep(memo, blocks, 4.2, 4.0);  // stopped at its bound: the cost is at least 4.2
  ASSERT_NE(find(memo, blocks, 4.2), nullptr);
  ASSERT_NE(find(memo, blocks, 3.0), nullptr);
  EXPECT_EQ(find(memo, blocks, 4.5), nullptr);
  EXPECT_EQ(find(memo, blocks, kNone), nullptr);
  // Summed again in full: that is what it gives from then on.
  keep(memo, blocks, 4.7, kNone);
  const double* got = find(memo, blocks, 100.0);
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(*got, 4.7);
}

TEST(CostMemo, CandidatesAreTheSameOnlyBitForBit) {
  CostMemo memo;
  keep(memo, {{0.0, 0.5}, {1.0, 0.0}}, 1.0, kNone);
  EXPECT_EQ(find(memo, {{-0.0, 0.5}, {1.0, 0.0}}, kNone), nullptr);
  EXPECT_EQ(find(memo, {{0.0, 0.5}, {1.0, std::nextafter(0.0, 1.0)}}, kNone), nullptr);
  EXPECT_EQ(find(memo, {{0.5, 0.0}, {0.0, 1.0}}, kNone), nullptr);  // the same values, moved
  EXPECT_EQ(find(memo, {{0.0, 0.5}}, kNone), nullptr);              // fewer blocks
  EXPECT_NE(find(memo, {{0.0, 0.5}, {1.0, 0.0}}, kNone), nullptr);
}

TEST(CostMemo, ClearForgetsEveryCost) {
  CostMemo memo;
  keep(memo, {{1.0, 1.0}}, 2.0, kNone);
  memo.clear();
  EXPECT_EQ(find(memo, {{1.0, 1.0}}, kNone), nullptr);
  keep(memo, {{1.0, 1.0}, {2.0, 2.0}}, 3.0, kNone);  // another width after clearing
  EXPECT_NE(find(memo, {{1.0, 1.0}, {2.0, 2.0}}, kNone), nullptr);
}

// More than its first table holds, on Twiddle's grid of halved and grown steps, whose
// controls share most of their bits.
TEST(CostMemo, KeepsThousandsOfCandidatesOnTwiddlesGrid) {
  CostMemo memo;
  auto candidate = [](int k) {
    return std::vector<Controls>{
        {0.5 * (k % 40), 0.25 * (k / 40 % 40)}, {1.5 * (k / 1600), 0.0}, {0.0, 1.0}};
  };
  constexpr int kCount = 6000;
  for (int k = 0; k < kCount; ++k) keep(memo, candidate(k), k, kNone);
  for (int k = 0; k < kCount; ++k) {
    const double* got = find(memo, candidate(k), kNone);
    ASSERT_NE(got, nullptr) << k;
    ASSERT_EQ(*got, k);
  }
}

TEST(CostMemo, PastItsMostKeptCandidatesOrBlocksTheRestAreSummed) {
  CostMemo memo;
  auto candidate = [](std::size_t k) {
    return std::vector<Controls>{{static_cast<double>(k), 0.0}};
  };
  for (std::size_t k = 0; k < CostMemo::kMostKept + 100; ++k) keep(memo, candidate(k), 1.0, kNone);
  EXPECT_NE(find(memo, candidate(CostMemo::kMostKept - 1), kNone), nullptr);
  EXPECT_EQ(find(memo, candidate(CostMemo::kMostKept), kNone), nullptr);
  EXPECT_EQ(find(memo, candidate(CostMemo::kMostKept + 99), kNone), nullptr);
  // The longest horizon's 201 blocks (200 points, decimation 1): fewer candidates fit.
  memo.clear();
  constexpr std::size_t kWide = 201, kFit = CostMemo::kMostKeptBlocks / kWide;
  auto wide = [&](std::size_t k) {
    std::vector<Controls> blocks(kWide);
    blocks[k % kWide].jerk = static_cast<double>(k + 1);
    return blocks;
  };
  for (std::size_t k = 0; k < kFit + 10; ++k) keep(memo, wide(k), 1.0, kNone);
  EXPECT_NE(find(memo, wide(kFit - 1), kNone), nullptr);
  EXPECT_EQ(find(memo, wide(kFit), kNone), nullptr);
}

// The planner with its memo against summing every candidate: the same plans and costs,
// bit for bit, in traffic (both steering runs and the brake start repeat candidates).
TEST(CostMemo, ThePlannerPlansTheSameAsSummingEveryCandidate) {
  // An obstacle ahead, a slower vehicle in the next lane and a faster one behind in it.
  const std::vector<Track> tracks{test::hdv_at({22, 1.25, 0, 0, 0, 0}),
                                  test::hdv_at({8, 3.75, 0, 11, 0, 0}),
                                  test::hdv_at({-10, 3.75, 0, 18, 0, 0})};
  const Weights w = default_weights();
  std::vector<cost::Opponent> opp;
  for (const Track& t : tracks) opp.push_back({&t, w.overlap_hdv, w.collision_hdv});
  const cost::CostContext c{{0, 1.25, 0, 15, 0, 0}, 0.0,          4.0, 1.8,
                            Prediction{},           Road{3, 2.5}, w,   opp};
  PlannerSettings settings = default_planner();
  settings.brake_start_decel = 6.0;
  PlannerScratch scratch;
  int evaluations = 0;
  // Warm from a solution, as the closed loop starts (planner.hpp): the runs then reject
  // most steps alike and try the same candidates.
  const std::vector<Controls> zeros(static_cast<std::size_t>(c.prediction.blocks_touched(0.0)));
  const std::vector<Controls> warm =
      optimise(c, zeros, zeros, settings, 0, scratch, evaluations).controls;
  evaluations = 0;
  const Plan memo = optimise(c, warm, warm, settings, 0, scratch, evaluations);
  // Twiddle's two runs and the brake start as optimise() makes them, each candidate summed.
  cost::CostScratch s;
  cost::begin(c, s);
  const std::size_t n = warm.size();
  std::vector<Controls> blocks(n);
  std::set<std::vector<double>> tried;
  int repeats = 0;
  auto sum = [&](std::span<const double> x, double bound) {
    for (std::size_t b = 0; b < n; ++b)
      blocks[b] = {x[2 * b] * settings.jerk_unit, x[2 * b + 1] * settings.yaw_accel_unit};
    repeats += !tried.emplace(x.begin(), x.end()).second;
    return cost::total(c, blocks, s, bound);
  };
  const TwiddleOptions options{settings.tolerance, settings.grow, settings.shrink,
                               settings.max_evaluations};
  Plan plain{{}, kNone};
  int plain_evaluations = 2;
  auto run = [&](std::span<const Controls> start, double steer) {
    std::vector<double> x, step;
    for (const Controls& b : start) {
      x.insert(x.end(), {b.jerk / settings.jerk_unit, b.yaw_accel / settings.yaw_accel_unit});
      step.insert(step.end(), {1.0, steer});
    }
    const double cost = twiddle_in_place(sum, x, step, options, plain_evaluations);
    if (!(cost < plain.cost)) return;
    plain.cost = cost;
    plain.controls.clear();
    for (std::size_t b = 0; b < n; ++b)
      plain.controls.push_back(
          {x[2 * b] * settings.jerk_unit, x[2 * b + 1] * settings.yaw_accel_unit});
  };
  run(warm, +1.0);
  run(warm, -1.0);
  std::vector<Controls> brake;
  brake_straight(c, settings.brake_start_decel, brake);
  ++plain_evaluations;
  if (cost::total(c, brake, s) < plain.cost) run(brake, +1.0);

  EXPECT_GT(repeats, 10);  // the memo had candidates to give
  EXPECT_EQ(evaluations, plain_evaluations);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(memo.cost), std::bit_cast<std::uint64_t>(plain.cost));
  ASSERT_EQ(memo.controls.size(), plain.controls.size());
  for (std::size_t b = 0; b < n; ++b) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(memo.controls[b].jerk),
              std::bit_cast<std::uint64_t>(plain.controls[b].jerk));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(memo.controls[b].yaw_accel),
              std::bit_cast<std::uint64_t>(plain.controls[b].yaw_accel));
  }
}

}  // namespace
}  // namespace dvp::sim
