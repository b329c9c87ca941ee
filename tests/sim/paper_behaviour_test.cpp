// Acceptance: the paper's qualitative results (issue 3's table), one test per check,
// on runs the simulator produces in-process from the shipped scenario files. Every
// check of a use-case is asserted; all 29 hold with the shipped weights, and issue 17's
// 4 for the symmetric race with the remedies on.
#include <string>

#include <gtest/gtest.h>

#include "dvp/sim/behaviour.hpp"
#include "dvp/sim/simulator.hpp"

namespace dvp::sim {
namespace {

class PaperBehaviour : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperBehaviour, Holds) {
  const std::string& scenario = GetParam();
  const auto run = simulate(load_scenario(std::string(DVP_SOURCE_DIR "/scenarios/") + scenario + ".toml"), {2});
  const auto checks = paper_checks(run);
  ASSERT_FALSE(checks.empty());
  for (const auto& c : checks) EXPECT_TRUE(c.pass) << scenario << ": " << c.name << " - measured " << c.measured;
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperBehaviour,
                         ::testing::Values("fig1_two_mevs", "fig2_three_mevs_4_lanes", "fig3_three_mevs_3_lanes",
                                           "fig4_five_mevs", "fig5_race_symmetric", "fig5_race_offset_5m",
                                           "fig5_race_symmetric_mitigated"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace dvp::sim
