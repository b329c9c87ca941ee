#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "collision.hpp"
#include "dvp/record/geometry.hpp"
#include "pair_terms.hpp"
#include "test_util.hpp"

namespace dvp::sim::cost {
namespace {
using test::at;
using test::track_of;

TEST(CostCollision, SeverityIsRelativeSpeedSquaredPlusQuarterSlowerSpeedSquared) {
  // 15 m/s into a standing obstacle: 225 + 0; two cars 15 and 10 m/s the same way: 25 + 25.
  EXPECT_DOUBLE_EQ(collision_severity(15, 0, 0, 0), 225.0);
  EXPECT_DOUBLE_EQ(collision_severity(15, 0, 10, 0), 25.0 + 25.0);
}

TEST(CostCollision, CountedOnceAtTheFirstOverlap) {
  // Overlaps at points 1 and 2; the cost uses point 1's speeds only.
  const std::vector<TrajectoryPoint> own{at(0, 0, 15), at(18.5, 0, 12), at(19, 0, 5)};
  const Track obstacle = track_of({{22, 0, 0, 0, 0, 0}, {22, 0, 0, 0, 0, 0}, {22, 0, 0, 0, 0, 0}});
  EXPECT_DOUBLE_EQ(collision(own, 2.0, 0.9, obstacle, 10.0, 0.0), 10.0 * 144.0);
}

TEST(CostCollision, InflationCatchesNearMisses) {
  // Centres 4.2 m apart with 4 m long cars: a miss by 0.2 m, caught by a 0.3 m inflation.
  const std::vector<TrajectoryPoint> own{at(0, 0, 10)};
  const Track other = track_of({{4.2, 0, 0, 0, 0, 0}});
  EXPECT_EQ(collision(own, 2.0, 0.9, other, 1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(collision(own, 2.0, 0.9, other, 1.0, 0.3), 100.0);
}

TEST(CostCollision, ZeroWeightCostsNothing) {
  const std::vector<TrajectoryPoint> own{at(0, 0, 10)};
  EXPECT_EQ(collision(own, 2.0, 0.9, track_of({{0, 0, 0, 0, 0, 0}}), 0.0, 0.3), 0.0);
}

// The cost's shortcuts before the rectangle test never change what the
// test says, for any two headings and right at contact: a hit exactly where
// boxes_overlap finds one.
TEST(CostCollision, HitsExactlyWhereTheRectanglesOverlapAtAnyHeading) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> angle(-3.14159265358979, 3.14159265358979), unit(0.0, 1.0);
  const double inflation = 0.3, hla = 2.0 + inflation / 2, hwa = 0.9 + inflation / 2;
  const double hlb = 2.25 + inflation / 2, hwb = 1.0 + inflation / 2;
  int hits = 0, misses = 0;
  for (int k = 0; k < 20000; ++k) {
    const double ha = angle(rng), hb = angle(rng), dir = angle(rng);
    const TrajectoryPoint a = test::at(10.0, 3.0, 12.0, ha);
    auto overlap_at = [&](double r) {
      const double bx = 10.0 + r * std::cos(dir), by = 3.0 + r * std::sin(dir);
      return boxes_overlap(Eigen::Vector2d(bx - 10.0, by - 3.0), a.cos_h, a.sin_h, hla, hwa,
                           std::cos(hb), std::sin(hb), hlb, hwb);
    };
    // The contact distance along `dir`, then a hair, a millimetre or more either side.
    double lo = 0.0, hi = 10.0;
    for (int b = 0; b < 60; ++b) (overlap_at((lo + hi) / 2) ? lo : hi) = (lo + hi) / 2;
    const double offsets[] = {-1e-2, -1e-3, -1e-9, 0.0, 1e-9, 1e-3, 1.1e-3, 1e-2};
    const double r = hi + offsets[k % 8] * (0.5 + unit(rng));
    const VehicleState bs{10.0 + r * std::cos(dir), 3.0 + r * std::sin(dir), hb, 8.0, 0.0, 0.0};
    const Track b = track_of({bs}, 2 * 2.25, 2 * 1.0);
    const bool expected = overlap_at(r);
    ASSERT_EQ(collision({&a, 1}, 2.0, 0.9, b, 1.0, inflation) > 0.0, expected)
        << "ha " << ha << " hb " << hb << " dir " << dir << " r " << r;
    (expected ? hits : misses) += 1;
  }
  EXPECT_GT(hits, 5000);
  EXPECT_GT(misses, 5000);
}

// With III.A on, pair_terms skips its rectangle search when no point came within the
// bounding circles' reach: it must find the same first hit, from any point
// on, as the search alone does.
TEST(CostCollision, OverlapOnFindsTheSameFirstHitAsTheSearchAlone) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> gap(-2.0, 12.0), side(-3.0, 3.0), turn(-0.4, 0.4);
  const OverlapThresholds t{0.5, 19.1, 1.99};
  int hits = 0, misses = 0;
  for (int k = 0; k < 5000; ++k) {
    std::vector<TrajectoryPoint> own;
    std::vector<VehicleState> other;
    const double dx = gap(rng), dy = side(rng), heading = turn(rng);
    for (int i = 0; i < 23; ++i) {
      own.push_back(test::at(1.0 * i, 0.1 * i * heading, 12.0, heading));
      other.push_back({dx + 0.6 * i, dy - 0.05 * i, -heading, 8.0, 0.0, 0.0});
    }
    const Track b = test::track_of(other);
    const std::size_t from = static_cast<std::size_t>(k % 23);
    const PairGeometry alone = pair_geometry(t, 2.0, 0.9, b, 0.3, 0.0, 1.0);
    const PairGeometry both = pair_geometry(t, 2.0, 0.9, b, 0.3, 1.0, 1.0);
    std::vector<PairSums> sums(own.size());
    int hit_alone = -1, hit_both = -1;
    pair_terms(own, b, alone, from, {}, {}, hit_alone);
    pair_terms(own, b, both, from, {}, sums, hit_both);
    ASSERT_EQ(hit_both, hit_alone)
        << "dx " << dx << " dy " << dy << " heading " << heading << " from " << from;
    (hit_alone >= 0 ? hits : misses) += 1;
  }
  EXPECT_GT(hits, 500);
  EXPECT_GT(misses, 500);
}

}  // namespace
}  // namespace dvp::sim::cost
