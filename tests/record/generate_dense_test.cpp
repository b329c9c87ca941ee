// The dense style (generate.hpp's dense_ranges): the same (seed, index) gives the same
// bytes, every candidate loads inside its ranges with cut-ins among them, no HDV starts
// behind an MEV in its lane, and two HDVs never meet, cut-ins included.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "dvp/record/generate.hpp"
#include "dvp/record/geometry.hpp"
#include "dvp/record/recorded_track.hpp"

namespace dvp::record {
namespace {

namespace dr = dense_ranges;
namespace gr = generate_ranges;

GeneratedScenario dense(std::uint64_t seed, std::uint64_t i) {
  return generate_scenario(seed, i, GeneratorStyle::kDense);
}

TEST(GenerateDense, SameSeedAndIndexGiveTheSameBytesAndDifferFromTheDefaultStyle) {
  for (std::uint64_t i = 0; i < 5; ++i) EXPECT_EQ(dense(3, i).toml_text, dense(3, i).toml_text);
  EXPECT_NE(dense(3, 0).toml_text, dense(3, 1).toml_text);
  EXPECT_EQ(dense(3, 0).scenario.name, "dense_3_00000");
  EXPECT_EQ(generate_scenario(3, 0).scenario.name, "gen_3_00000");
}

TEST(GenerateDense, CandidatesLoadInsideTheRangesWithCutIns) {
  int cut_ins = 0, most = 0;
  for (std::uint64_t i = 0; i < 200; ++i) {
    const Scenario sc = dense(5, i).scenario;
    EXPECT_EQ(sc.profile, Profile::kSafe);
    EXPECT_GE(sc.road.lanes, dr::kMinLanes);
    EXPECT_LE(sc.road.lanes, dr::kMaxLanes);
    EXPECT_LE(static_cast<int>(sc.vehicles.size()), dr::kMaxVehicles);
    most = std::max(most, static_cast<int>(sc.vehicles.size()));
    int mevs = 0;
    for (const auto& v : sc.vehicles) {
      if (v.spec.kind == VehicleKind::kMev) {
        ++mevs;
        EXPECT_TRUE(dr::kMevSpeedMps.contains(v.initial.speed));
      }
      if (!v.track) continue;
      ++cut_ins;
      // Into the next lane, ending at that lane's centre.
      const auto& s = v.track->samples;
      EXPECT_EQ(std::abs(sc.road.lane_at(s.back().y) - sc.road.lane_at(s.front().y)), 1);
      EXPECT_DOUBLE_EQ(s.back().y, sc.road.lane_centre_m(sc.road.lane_at(s.back().y)));
    }
    EXPECT_GE(mevs, dr::kMinMevs);
    EXPECT_LE(mevs, dr::kMaxMevs);
  }
  EXPECT_GT(cut_ins, 20);
  EXPECT_GT(most, 6);  // denser than IV.B.1's six
}

// Where a vehicle of the scenario is at t: its track, or its speed held.
VehicleState where(const VehicleSetup& v, double t) {
  if (v.track) return state_on_track(*v.track, t);
  VehicleState s = v.initial;
  s.x += s.speed * t;
  return s;
}

TEST(GenerateDense, NoHdvBehindAnMevInItsLaneAndHdvsNeverMeet) {
  int hdv_pairs = 0;
  for (std::uint64_t i = 0; i < 150; ++i) {
    const Scenario sc = dense(9, i).scenario;
    for (const auto& a : sc.vehicles) {
      for (const auto& b : sc.vehicles) {
        if (&a == &b || a.spec.kind != VehicleKind::kHdv) continue;
        if (b.spec.kind == VehicleKind::kMev) {
          const bool same_lane =
              std::abs(a.initial.y - b.initial.y) < gr::kWidthM + gr::kSideClearanceM;
          EXPECT_FALSE(same_lane && a.initial.x < b.initial.x)
              << sc.name << ": " << a.spec.id << " starts behind " << b.spec.id;
          continue;
        }
        ++hdv_pairs;
        for (double t = 0.0; t <= sc.duration_s; t += 0.04) {
          const VehicleState p = where(a, t), q = where(b, t);
          ASSERT_FALSE(
              boxes_overlap({{p.x, p.y}, p.heading, a.spec.length_m / 2, a.spec.width_m / 2},
                            {{q.x, q.y}, q.heading, b.spec.length_m / 2, b.spec.width_m / 2}))
              << sc.name << ": " << a.spec.id << " meets " << b.spec.id << " at " << t << " s";
        }
      }
    }
  }
  EXPECT_GT(hdv_pairs, 100);
}

}  // namespace
}  // namespace dvp::record
