// record::classify_collisions: each MEV collision is avoidable by braking,
// MEV-MEV or other, by the criterion of collision_class.hpp, on hand-made records.
#include "dvp/record/collision_class.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dvp/record/weights.hpp"

namespace dvp::record {
namespace {

constexpr double kDt = 0.04;

VehicleSpec spec(const char* id, VehicleKind kind) { return {id, kind, 4.0, 1.8}; }

// A record of `steps` steps in which each vehicle moves at constant velocity (its
// initial state's speed along x), stopping where the collision at `collision_step` is.
RunRecord straight_run(std::vector<std::pair<VehicleSpec, VehicleState>> vehicles, int steps,
                       int collision_step) {
  RunRecord r;
  r.scenario.dt_s = kDt;
  r.scenario.weights = default_weights();
  for (int k = 0; k < steps; ++k) {
    StepRecord st{k, k * kDt, {}};
    for (const auto& [s, v0] : vehicles) {
      VehicleState v = v0;
      const int moving = std::min(k, collision_step);
      v.x += v0.speed * moving * kDt;
      if (k >= collision_step) v.speed = 0.0;
      st.vehicles.push_back({s, v, k >= collision_step, {}, {}, 0.0, std::nullopt, {}});
    }
    r.steps.push_back(st);
  }
  return r;
}

TEST(CollisionClass, DrivingIntoAnObstacleItCouldHaveBrakedForIsAvoidable) {
  // 10 m/s at a stationary obstacle 16 m (bumper to bumper) ahead: stopping needs
  // 100 / 32 = 3.125 m/s^2, far below 80 % of the 10 m/s^2 limit.
  const int hit = static_cast<int>(std::ceil(16.0 / (10.0 * kDt)));
  RunRecord r = straight_run({{spec("M1", VehicleKind::kMev), {0, 1.25, 0, 10, 0, 0}},
                              {spec("H1", VehicleKind::kHdv), {20, 1.25, 0, 0, 0, 0}}},
                             100, hit);
  r.collisions.push_back({hit, "M1", "H1", 1.0});
  const auto c = classify_collisions(r);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionClass::kAvoidableByBraking);
  EXPECT_NEAR(c[0].braking_needed_mps2, 100.0 / 32.0, 0.02);
}

TEST(CollisionClass, TooCloseToStopIsOther) {
  // 15 m/s at an obstacle 2 m ahead: stopping needs 56 m/s^2, beyond any brake.
  RunRecord r = straight_run({{spec("M1", VehicleKind::kMev), {0, 1.25, 0, 15, 0, 0}},
                              {spec("H1", VehicleKind::kHdv), {6, 1.25, 0, 0, 0, 0}}},
                             50, 4);
  r.collisions.push_back({4, "M1", "H1", 1.0});
  const auto c = classify_collisions(r);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionClass::kOther);
  EXPECT_TRUE(std::isinf(c[0].braking_needed_mps2));
}

TEST(CollisionClass, NeedingMoreThanTheMarginIsNotAvoidable) {
  // 15 m/s, 12.5 m ahead: 9 m/s^2, above 80 % of 10 m/s^2; two MEVs, so MEV-MEV.
  RunRecord r = straight_run({{spec("M1", VehicleKind::kMev), {0, 1.25, 0, 15, 0, 0}},
                              {spec("M2", VehicleKind::kMev), {16.5, 1.25, 0, 0, 0, 0}}},
                             60, 21);
  r.collisions.push_back({21, "M1", "M2", 1.0});
  const auto c = classify_collisions(r);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionClass::kMevMev);
  EXPECT_NEAR(c[0].braking_needed_mps2, 9.0, 0.05);
}

TEST(CollisionClass, HdvPairsAreNotListed) {
  RunRecord r = straight_run({{spec("H1", VehicleKind::kHdv), {0, 1.25, 0, 10, 0, 0}},
                              {spec("H2", VehicleKind::kHdv), {20, 1.25, 0, 0, 0, 0}}},
                             60, 40);
  r.collisions.push_back({40, "H1", "H2", 1.0});
  EXPECT_TRUE(classify_collisions(r).empty());
}

TEST(CollisionClass, BeingHitFromTheSideIsNotTheBrakersFault) {
  // M2 beside M1 steers into it: M1 braking straight cannot get out of the way of a car
  // already level with it, but M2 braking straight (never turning) would have missed.
  RunRecord r = straight_run({{spec("M1", VehicleKind::kMev), {0, 1.25, 0, 10, 0, 0}},
                              {spec("M2", VehicleKind::kMev), {0, 3.75, 0, 10, 0, 0}}},
                             30, 8);
  for (auto& st : r.steps) {
    auto& m2 = st.vehicles[1].state;
    m2.y = 3.75 - 0.1 * std::min(st.step, 8);  // within 1.8 m of M1's y from step 8
  }
  r.collisions.push_back({8, "M1", "M2", 1.0});
  const auto c = classify_collisions(r);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, CollisionClass::kAvoidableByBraking);
  EXPECT_EQ(c[0].braking_needed_mps2, 0.0);  // M2 holding its lane was enough
  EXPECT_TRUE(std::isinf(braking_needed(r, 0, 1, 8)));
}

}  // namespace
}  // namespace dvp::record
