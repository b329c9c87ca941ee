// Simulation's phases (II.E) where they do more than the paper's loop: the worker pool and
// per-worker scratch in plan(), the x pre-check of commit()'s pairwise collision test.
#include "simulation.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dvp/sim/simulator.hpp"

namespace dvp::sim {
namespace {

VehicleSetup vehicle(const std::string& id, VehicleKind kind, const VehicleState& s) {
  return {{id, kind, 4.0, 1.8}, s};
}

// Two stationary 4 x 1.8 m HDVs turned so their diagonals lie along x, tip to tip
// `gap` apart: the farthest apart along x two rectangles can be and still overlap.
Scenario diagonal_pair(double gap) {
  Scenario sc;
  sc.duration_s = 0.04;
  const double heading = -std::atan2(0.9, 2.0), reach = 2.0 * std::hypot(2.0, 0.9);
  sc.vehicles.push_back(vehicle("H1", VehicleKind::kHdv, {0, 3.75, heading, 0, 0, 0}));
  sc.vehicles.push_back(vehicle("H2", VehicleKind::kHdv, {reach + gap, 3.75, heading, 0, 0, 0}));
  return sc;
}

TEST(Simulation, CommitFindsRectanglesThatOverlapAtTheirFarthestAlongX) {
  EXPECT_EQ(simulate(diagonal_pair(-1e-4), {1}).collisions.size(), 1u);
  EXPECT_EQ(simulate(diagonal_pair(-1e-9), {1}).collisions.size(), 1u);
  EXPECT_TRUE(simulate(diagonal_pair(1e-4), {1}).collisions.empty());
}

// A dense road: rows of MEVs, an obstacle, and MEVs that collide (halted ones plan too).
Scenario crowd() {
  Scenario sc;
  sc.duration_s = 0.4;
  for (int i = 0; i < 15; ++i) {
    sc.vehicles.push_back(vehicle(fmt::format("M{}", i), VehicleKind::kMev,
                                  {-14.0 * (i / 3), 1.25 + 2.5 * (i % 3), 0, 12, 0, 0}));
  }
  sc.vehicles.push_back(vehicle("H1", VehicleKind::kHdv, {25, 3.75, 0, 0, 0, 0}));
  sc.vehicles.push_back(vehicle("H2", VehicleKind::kHdv, {8, 1.25, 0, 0, 0, 0}));
  return sc;
}

TEST(Simulation, SameRecordAtEveryThreadCount) {
  const Scenario sc = crowd();
  const RunRecord one = simulate(sc, {1});
  EXPECT_FALSE(one.collisions.empty());  // the halted path is exercised
  for (const int threads : {2, 3, 16})
    EXPECT_TRUE(simulate(sc, {threads}) == one) << threads << " threads";
}

// plan() may change its thread count between steps; the scratch each worker gets then
// has planned other MEVs, which must not matter.
TEST(Simulation, SameResultsWhenTheThreadCountChangesBetweenSteps) {
  const Scenario sc = crowd();
  Simulation a(sc), b(sc);
  std::vector<CollisionRecord> ca, cb;
  for (int k = 0; k < 6; ++k) {
    a.prepare();
    b.prepare();
    a.plan(1);
    b.plan(1 + k % 3);
    for (std::size_t m = 0; m < 15; ++m) {
      ASSERT_EQ(a.result(m).planned.controls, b.result(m).planned.controls)
          << "step " << k << " MEV " << m;
      ASSERT_EQ(a.result(m).importance, b.result(m).importance);
    }
    EXPECT_TRUE(a.record() == b.record());
    a.commit(ca);
    b.commit(cb);
  }
  EXPECT_EQ(ca, cb);
}

}  // namespace
}  // namespace dvp::sim
