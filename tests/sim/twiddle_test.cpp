#include "twiddle.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dvp::sim {
namespace {

TEST(Twiddle, FindsTheMinimumOfAShiftedQuadratic) {
  auto f = [](std::span<const double> x) {
    return std::pow(x[0] - 3, 2) + 2 * std::pow(x[1] + 1, 2) + 5;
  };
  const std::vector<double> x0{0, 0}, steps{1, 1};
  const auto r = twiddle(f, x0, steps, {.tolerance = 1e-6});
  EXPECT_NEAR(r.x[0], 3, 1e-3);
  EXPECT_NEAR(r.x[1], -1, 1e-3);
  EXPECT_NEAR(r.cost, 5, 1e-6);
  EXPECT_GT(r.evaluations, 10);
}

TEST(Twiddle, WorksOnADiscontinuousCost) {
  auto f = [](std::span<const double> x) { return std::floor(std::abs(x[0] - 7.3)); };
  const std::vector<double> x0{0}, steps{1};
  const auto r = twiddle(f, x0, steps, {.tolerance = 1e-3});
  EXPECT_EQ(r.cost, 0.0);
}

TEST(Twiddle, StopsAtTheEvaluationBudget) {
  auto f = [](std::span<const double> x) { return -x[0]; };  // unbounded below
  const std::vector<double> x0{0}, steps{1};
  const auto r = twiddle(f, x0, steps, {.max_evaluations = 50});
  EXPECT_EQ(r.evaluations, 50);
}

TEST(Twiddle, SignOfTheFirstStepPicksTheValleyFound) {
  // Two equal minima at -2 and +2: the first step's direction decides (II.B hint).
  auto f = [](std::span<const double> x) { return std::pow(x[0] * x[0] - 4, 2); };
  const std::vector<double> x0{0}, left{1}, right{-1};
  EXPECT_NEAR(twiddle(f, x0, left, {.tolerance = 1e-6}).x[0], 2, 1e-3);
  EXPECT_NEAR(twiddle(f, x0, right, {.tolerance = 1e-6}).x[0], -2, 1e-3);
}

TEST(Twiddle, ACostToldTheBoundMayAnswerAnythingAboveItAndNothingChanges) {
  auto f = [](std::span<const double> x) {
    return std::pow(x[0] - 1.7, 2) + std::abs(x[1] * x[0] + 0.3) + 1;
  };
  int told = 0;
  // Where the true cost is not below the bound, it answers the bound plus junk.
  auto bounded = [&](std::span<const double> x, double bound) {
    const double c = f(x);
    if (c < bound) return c;
    ++told;
    return bound + 1e6 * (told % 3);
  };
  const std::vector<double> x0{0, 0}, steps{1, -1};
  const auto plain = twiddle(f, x0, steps, {.tolerance = 1e-6});
  const auto cut = twiddle(bounded, x0, steps, {.tolerance = 1e-6});
  EXPECT_EQ(cut.x, plain.x);
  EXPECT_EQ(cut.cost, plain.cost);
  EXPECT_EQ(cut.evaluations, plain.evaluations);
  EXPECT_GT(told, 10);
}

}  // namespace
}  // namespace dvp::sim
