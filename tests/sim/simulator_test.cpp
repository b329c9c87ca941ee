#include "dvp/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dvp/record/record.hpp"
#include "record_names.hpp"

namespace dvp::sim {
namespace {

VehicleSetup vehicle(const char* id, VehicleKind kind, double x, double y, double speed) {
  return {{id, kind, 4.0, 1.8}, {x, y, 0.0, speed, 0.0, 0.0}};
}

Scenario two_mevs_and_obstacle(bool with_m1 = true) {
  Scenario sc;
  sc.name = "two_mevs_and_obstacle";
  sc.duration_s = 0.12;
  sc.weights = default_weights();
  if (with_m1) sc.vehicles.push_back(vehicle("M1", VehicleKind::kMev, 0, 1.25, 15));
  sc.vehicles.push_back(vehicle("M2", VehicleKind::kMev, 0, 3.75, 15));
  sc.vehicles.push_back(vehicle("H1", VehicleKind::kHdv, 22, 1.25, 0));
  return sc;
}

const VehicleRecord& find(const StepRecord& s, const std::string& id) {
  for (const auto& v : s.vehicles) {
    if (v.spec.id == id) return v;
  }
  ADD_FAILURE() << "no vehicle " << id;
  return s.vehicles.front();
}

double dy(const VehicleRecord& v, const TrajectoryRecord& t) {
  return t.points.back().y - v.state.y;
}

TEST(Simulator, NothingIsSensedAtStepZero) {
  const auto r = simulate(two_mevs_and_obstacle());
  const auto& m1 = find(r.steps[0], "M1");
  EXPECT_NEAR(dy(m1, *m1.planned), 0.0, 1e-9);
  EXPECT_NEAR(dy(m1, *m1.desired), 0.0, 1e-9);
  // At step 1 the obstacle sensed at step 0 is avoided in M1's desired trajectory.
  const auto& m1_1 = find(r.steps[1], "M1");
  EXPECT_GT(std::abs(dy(m1_1, *m1_1.desired)), 0.3);
}

TEST(Simulator, MessagesAreFirstUsedOneStepLater) {
  // II.E: M1's desired swerve made at step 1 reaches M2 at step 2. At step 1 M2 only
  // knows M1's straight step-0 plans (beyond the lateral threshold), so it plans
  // exactly as it would with no M1 at all; at step 2 it reacts.
  const auto both = simulate(two_mevs_and_obstacle(true));
  const auto alone = simulate(two_mevs_and_obstacle(false));
  EXPECT_EQ(find(both.steps[1], "M2").planned, find(alone.steps[1], "M2").planned);
  EXPECT_NE(find(both.steps[2], "M2").planned, find(alone.steps[2], "M2").planned);
}

// IV.A: with M2 non-cooperative, M1 perceives M2 as it perceives an HDV, in both of its
// optimisations alike, so its planned and desired trajectories agree (with M2
// cooperating they differ from step 1: desire a swerve, plan to brake, II.A); and M2
// broadcasts nothing: one trajectory, importance 0.
TEST(Simulator, ANonCooperativeMevIsSeenAsAnHdvAndBroadcastsNothing) {
  auto sc = two_mevs_and_obstacle();
  sc.duration_s = 0.2;
  const auto cooperating = simulate(sc, {1});
  EXPECT_NE(find(cooperating.steps[1], "M1").planned->points,
            find(cooperating.steps[1], "M1").desired->points);
  sc.vehicles[1].spec.mode = Mode::kNonCooperative;
  const auto r = simulate(sc, {1});
  for (const auto& st : r.steps) {
    const auto& m1 = find(st, "M1");
    const auto& m2 = find(st, "M2");
    EXPECT_EQ(m1.planned->points, m1.desired->points) << "step " << st.step;
    EXPECT_EQ(m2.planned, m2.desired) << "step " << st.step;
    EXPECT_EQ(m2.importance, 0.0);
  }
  // M2 seen as an HDV: M1's plan is the one it makes beside an HDV in M2's place that
  // M2's own motion matches (M2 keeps its lane at 15 m/s here, having no one to help).
  auto with_hdv = sc;
  with_hdv.vehicles[1].spec.kind = VehicleKind::kHdv;
  const auto h = simulate(with_hdv, {1});
  EXPECT_EQ(find(r.steps[1], "M1").planned, find(h.steps[1], "M1").planned);
}

TEST(Simulator, SameScenarioGivesIdenticalBytes) {
  auto sc = two_mevs_and_obstacle();
  sc.duration_s = 0.4;
  EXPECT_EQ(to_json_text(simulate(sc, {1})), to_json_text(simulate(sc, {1})));
}

TEST(Simulator, OneAndTwoThreadsGiveIdenticalRuns) {
  auto sc = two_mevs_and_obstacle();
  sc.duration_s = 0.4;
  sc.vehicles.push_back(vehicle("M3", VehicleKind::kMev, 0, 6.25, 15));
  EXPECT_EQ(to_json_text(simulate(sc, {1})), to_json_text(simulate(sc, {2})));
}

TEST(Simulator, CollidingVehiclesStopAndArePairedOnce) {
  // II.B.1: an HDV catching up another; both halt and stay halted.
  Scenario sc;
  sc.name = "catch-up";
  sc.duration_s = 1.0;
  sc.weights = default_weights();
  sc.vehicles.push_back(vehicle("H1", VehicleKind::kHdv, 0, 1.25, 20));
  sc.vehicles.push_back(vehicle("H2", VehicleKind::kHdv, 10.1, 1.25, 10));
  const auto r = simulate(sc);
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_EQ(r.collisions[0].a, "H1");
  // The 6.1 m gap between the 4 m cars closes at 10 m/s: overlap from step 16 (0.64 s).
  EXPECT_EQ(r.collisions[0].step, 16);
  EXPECT_DOUBLE_EQ(r.collisions[0].cost, sc.weights.collision_hdv * (100.0 + 25.0));
  const auto& last = r.steps.back();
  EXPECT_EQ(last.vehicles[0].state.speed, 0.0);
  EXPECT_TRUE(last.vehicles[1].collided);
  EXPECT_EQ(last.vehicles[0].state.x, r.steps[16].vehicles[0].state.x);
}

TEST(Simulator, HaltingCostScoresLostSpeed) {
  Scenario sc;
  sc.name = "halting";
  sc.duration_s = 0.2;
  sc.weights = default_weights();
  sc.vehicles.push_back(vehicle("M1", VehicleKind::kMev, 0, 1.25, 15));
  const auto r = simulate(sc);
  const double dv = r.steps.back().vehicles[0].state.speed - 15.0;
  EXPECT_DOUBLE_EQ(r.outcome.halting_cost, sc.weights.halting * dv * dv);
  EXPECT_EQ(r.outcome.collision_cost, 0.0);
  EXPECT_EQ(r.steps.size(), 6u);  // steps 0..5 at 40 ms
}

}  // namespace
}  // namespace dvp::sim
