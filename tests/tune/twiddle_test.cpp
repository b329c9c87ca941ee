#include "dvp/tune/twiddle.hpp"

#include <gtest/gtest.h>

#include "functions.hpp"

namespace dvp::tune {

TEST(TuneTwiddle, ConvergesOnAQuadraticWithTheFullObjective) {
  const Point c = test::centre_point(4);
  SearchOptions s;
  s.budget = 2000;
  s.start = Point::Constant(4, 0.5);
  TwiddleOptions t;
  t.stochastic = false;
  std::size_t evaluations = 0;
  const auto r = twiddle(
      test::batch_of([&](const Point& x) { return test::sphere(x, c); }, &evaluations), s, t);
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.best - c).norm(), 0.01);
  EXPECT_LT(r.best_value, 1e-4);
  EXPECT_EQ(r.evaluations, evaluations);
  EXPECT_LE(r.evaluations, s.budget);
}

TEST(TuneTwiddle, StochasticModeScoresEachPassOnANewSample) {
  // Sample k shifts the minimum by a little: the paper's SGD-like scheme (IV.B.1).
  const Point c = test::centre_point(3);
  std::vector<std::size_t> samples;
  BatchObjective f = [&](const std::vector<Point>& points, std::size_t sample) {
    samples.push_back(sample);
    std::vector<double> out;
    for (const auto& p : points)
      out.push_back(test::sphere(p, c) + 0.001 * static_cast<double>(sample % 3));
    return out;
  };
  SearchOptions s;
  s.budget = 40;
  s.start = Point::Constant(3, 0.5);
  const auto r = twiddle(f, s);
  EXPECT_EQ(r.evaluations, 40u);
  ASSERT_GE(samples.size(), 8u);
  // Pass 0 on sample 1: the start and 3 trial steps; pass 1 on sample 2 starts by
  // scoring the current point again.
  EXPECT_EQ(samples[0], 1u);
  EXPECT_EQ(samples[3], 1u);
  EXPECT_EQ(samples[4], 2u);
  EXPECT_EQ(samples[8], 3u);
  EXPECT_LT(test::sphere(r.best, c), test::sphere(s.start, c));
}

TEST(TuneTwiddle, StopsAtTheBudgetAndReportsEveryBatch) {
  SearchOptions s;
  s.budget = 7;
  s.start = Point::Constant(5, 0.5);
  std::size_t reports = 0, last_evals = 0;
  s.observer = [&](const BatchReport& b) {
    ++reports;
    EXPECT_GT(b.evaluations, last_evals);
    last_evals = b.evaluations;
  };
  const auto r = twiddle(test::batch_of([](const Point& x) { return x.sum(); }), s);
  EXPECT_EQ(r.evaluations, 7u);
  EXPECT_EQ(reports, 7u);
  EXPECT_FALSE(r.converged);
}

}  // namespace dvp::tune
