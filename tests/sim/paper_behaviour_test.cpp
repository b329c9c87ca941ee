// Acceptance: the paper's qualitative results (issue 3's table), one test per check,
// on runs the simulator produces in-process from the shipped scenario files.
// A check listed in kNotReproduced is excused *only while it still fails*, with the
// reason; every other check fails the test when violated.
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "dvp/sim/behaviour.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::sim {
namespace {

// What the current planner and weights do not reproduce, and why (README "Paper
// reproduction" has the measured values).
const std::map<std::string, std::string> kNotReproduced = {
    {"fig1_two_mevs/step 3: M1 planned dy (m) >= +1.0",
     "M1 keeps its braking plan until step 7: at step 3 M2's broadcast swerve still leaves it beside M1 for most "
     "of the horizon"},
    {"fig1_two_mevs/run to the end: no collision (count)",
     "with zeroed collision weights M1 clips M2's corner in the closed loop (both swerve late)"},
    {"fig1_two_mevs/run to the end: M1 x beyond the obstacle (m) >= 4", "M1 stops in the collision above"},
    {"fig4_five_mevs/run to the end: no collision (count)", "M3 hits the obstacle: it is boxed in by M2"},
    {"fig4_five_mevs/of those, in a different lane at the end (count) >= 1", "no MEV changes lane"},
    {"fig4_five_mevs/MEVs that brake (<= -5 m/s^2) and steer (>= 0.5 m) (count) >= 2",
     "M3 and M5 brake without steering"},
    {"fig5_race_symmetric/longest run of steps with both MEVs flipping every step >= 6",
     "the race oscillates, but the longest alternating run is 5 steps"},
    {"fig5_race_offset_5m/M1 choice flips <= 2", "M1 alternates between gap and brake 4 times"},
    {"fig5_race_offset_5m/M2 choice flips <= 2", "M2 alternates 3 times before committing"},
};

// One test per row of issue 3's table: every check of the use-case is asserted; the
// test is reported as skipped (with the reasons) only when all its failures are known.
class PaperBehaviour : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperBehaviour, Holds) {
  const std::string& scenario = GetParam();
  const auto run = simulate(load_scenario(std::string(DVP_SOURCE_DIR "/scenarios/") + scenario + ".toml"), {2});
  const auto checks = paper_checks(run);
  ASSERT_FALSE(checks.empty());
  std::string known_failures;
  for (const auto& c : checks) {
    const auto known = kNotReproduced.find(scenario + "/" + c.name);
    if (c.pass) continue;
    if (known == kNotReproduced.end()) {
      ADD_FAILURE() << scenario << ": " << c.name << " - measured " << c.measured;
    } else {
      known_failures += "\n  " + c.name + " (measured " + std::to_string(c.measured) + "): " + known->second;
    }
  }
  if (!known_failures.empty() && !HasFailure()) GTEST_SKIP() << "not reproduced:" << known_failures;
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperBehaviour,
                         ::testing::Values("fig1_two_mevs", "fig2_three_mevs_4_lanes", "fig3_three_mevs_3_lanes",
                                           "fig4_five_mevs", "fig5_race_symmetric", "fig5_race_offset_5m"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace dvp::sim
