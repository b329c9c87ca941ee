#include "dvp/tune/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dvp::tune {

TEST(TuneRandom, SameSeedSameDrawsAndMomentsAreRight) {
  Rng a(7), b(7), c(8);
  double sum = 0, sum2 = 0, usum = 0;
  const int n = 20000;
  bool differs = false;
  for (int i = 0; i < n; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    if (x != c.normal()) differs = true;
    sum += x;
    sum2 += x * x;
    const double u = a.uniform();
    EXPECT_EQ(u, b.uniform());
    c.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    usum += u;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum2 / n, 1.0, 0.05);
  EXPECT_NEAR(usum / n, 0.5, 0.01);
}

TEST(TuneRandom, BelowStaysInRange) {
  Rng r(3);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    const auto v = r.below(3);
    ASSERT_LT(v, 3u);
    ++counts[v];
  }
  for (int c : counts) EXPECT_GT(c, 900);
}

}  // namespace dvp::tune
