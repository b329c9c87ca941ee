#include <gtest/gtest.h>

#include "dvp/record/scenario.hpp"
#include "dvp/sim/simulator.hpp"
#include "planner.hpp"
#include "simulation.hpp"

namespace dvp::sim {
namespace {

// The manoeuvre starts (sim/src/starts.hpp) on the closed-loop states of the offset race's
// follower (IV.C.2), which the paper's two Twiddle runs keep braking behind H1: never a
// dearer plan, and at some steps a clearly cheaper one.
TEST(PlannerStarts, NeverDearerAndSometimesClearlyCheaperOnTheOffsetRacesFollower) {
  const Scenario sc = load_scenario(DVP_SOURCE_DIR "/scenarios/fig5_race_offset_5m.toml");
  PlannerSettings paper = sc.planner, starts = sc.planner;
  paper.manoeuvre_starts = 0;
  starts.manoeuvre_starts = 1;
  Simulation sim(sc);
  std::vector<CollisionRecord> collisions;
  PlannerScratch scratch;
  int cheaper = 0;
  for (int k = 0; k < sc.steps(); ++k) {
    sim.prepare();
    if (k > 0) {
      const PlanInput in = sim.plan_input(0);  // M1
      const PlanResult a = plan_update(in, paper, scratch);
      const PlanResult b = plan_update(in, starts, scratch);
      EXPECT_LE(b.planned.cost, a.planned.cost) << "step " << k;
      EXPECT_LE(b.desired.cost, a.desired.cost) << "step " << k;
      cheaper += b.planned.cost < 0.95 * a.planned.cost;
    }
    sim.plan(1);
    sim.record();
    sim.commit(collisions);
  }
  EXPECT_GE(cheaper, 3);
}

// III.F carried over to the speed itself (cost/speed_deficit.cpp): the follower that
// stops behind H1 for good with the shipped weights moves on once the road is free.
TEST(SpeedDeficit, TheOffsetRacesFollowerMovesOnOnceTheGapIsFree) {
  LoadOptions o;
  o.overrides = {"duration_s=10"};
  const auto x_of_m1 = [&](const RunRecord& r) { return r.steps.back().vehicles[0].state.x; };
  const RunRecord stays =
      simulate(load_scenario(DVP_SOURCE_DIR "/scenarios/fig5_race_offset_5m.toml", o));
  o.overrides.push_back("weights.speed_deficit=0.02");
  const RunRecord moves =
      simulate(load_scenario(DVP_SOURCE_DIR "/scenarios/fig5_race_offset_5m.toml", o));
  EXPECT_LT(x_of_m1(stays), 23.0);  // H1's rear
  EXPECT_GT(x_of_m1(moves), 27.0);  // H1's front
  EXPECT_TRUE(moves.collisions.empty());
}

}  // namespace
}  // namespace dvp::sim
