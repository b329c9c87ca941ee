// II.A's rule, built directly: the planned optimisation avoids HDVs and other MEVs'
// planned and desired trajectories; the desired one only HDVs and desired trajectories;
// desired-trajectory weights carry the sender's importance K (III.C).
#include <gtest/gtest.h>

#include "opponents.hpp"

namespace dvp::sim::cost {
namespace {

TEST(CostOpponents, PlannedAndDesiredAvoidWhatIIASays) {
  Track hdv, m2_planned, m2_desired, m1_planned, m1_desired;
  Weights w;
  w.overlap_hdv = 1;
  w.collision_hdv = 2;
  w.overlap_planned = 3;
  w.collision_mev = 4;
  w.overlap_desired = 5;
  w.collision_desired = 6;
  const std::vector<Seen> seen{
      {VehicleKind::kMev, nullptr, &m1_planned, &m1_desired, 0.9},  // self
      {VehicleKind::kHdv, &hdv, nullptr, nullptr, std::nullopt},
      {VehicleKind::kMev, nullptr, &m2_planned, &m2_desired, 0.5},
  };
  std::vector<Opponent> planned, desired;
  opponents_for(seen, 0, w, 0.0, planned, desired);
  ASSERT_EQ(planned.size(), 3u);
  EXPECT_EQ(planned[0].track, &hdv);
  EXPECT_EQ(planned[0].overlap_weight, 1);
  EXPECT_EQ(planned[0].collision_weight, 2);
  EXPECT_EQ(planned[1].track, &m2_planned);
  EXPECT_EQ(planned[1].overlap_weight, 3);
  EXPECT_EQ(planned[1].collision_weight, 4);
  EXPECT_EQ(planned[2].track, &m2_desired);
  EXPECT_EQ(planned[2].overlap_weight, 5 * 0.5);
  EXPECT_EQ(planned[2].collision_weight, 6 * 0.5);
  // Desired: no other MEV's planned trajectory, and never its own.
  ASSERT_EQ(desired.size(), 2u);
  EXPECT_EQ(desired[0].track, &hdv);
  EXPECT_EQ(desired[1].track, &m2_desired);
  EXPECT_EQ(desired[1].overlap_weight, 5 * 0.5);
}

TEST(CostOpponents, AnMevWithoutAMessageIsNotAvoided) {
  Track t;
  const std::vector<Seen> seen{{VehicleKind::kMev, nullptr, &t, &t, 1.0},
                               {VehicleKind::kMev, nullptr, &t, &t, std::nullopt}};
  std::vector<Opponent> planned{{&t, 1, 1}}, desired;
  opponents_for(seen, 0, Weights{}, 0.0, planned, desired);
  EXPECT_TRUE(planned.empty());
  EXPECT_TRUE(desired.empty());
}

}  // namespace
}  // namespace dvp::sim::cost
