#include "dvp/tune/cmaes.hpp"

#include <gtest/gtest.h>

#include "functions.hpp"

namespace dvp::tune {

TEST(TuneCmaes, FindsTheShiftedSphereMinimumIn10D) {
  const Point c = test::centre_point(10);
  SearchOptions s;
  s.budget = 2500;
  s.seed = 3;
  s.start = Point::Constant(10, 0.8);
  const auto r = cmaes(test::batch_of([&](const Point& x) { return test::sphere(x, c); }), s);
  EXPECT_LE(r.evaluations, s.budget);
  EXPECT_LT(r.best_value, 1e-8);
}

TEST(TuneCmaes, FindsRastriginsGlobalMinimumIn2DWithALargePopulation) {
  const Point c = test::centre_point(2);
  SearchOptions s;
  s.budget = 3000;
  s.seed = 9;
  s.start = Point::Constant(2, 0.5);
  CmaesOptions o;
  o.population = 40;
  o.sigma = 0.3;
  const auto r = cmaes(test::batch_of([&](const Point& x) { return test::rastrigin(x, c); }), s, o);
  EXPECT_LT(r.best_value, 1e-4);
}

TEST(TuneCmaes, FirstBatchScoresTheStartAndSameSeedSameSearch) {
  const Point c = test::centre_point(4);
  std::vector<std::size_t> sizes;
  std::vector<Point> first;
  BatchObjective f = [&](const std::vector<Point>& pts, std::size_t) {
    if (sizes.empty()) first = pts;
    sizes.push_back(pts.size());
    std::vector<double> v;
    for (const auto& p : pts) v.push_back(test::sphere(p, c));
    return v;
  };
  SearchOptions s;
  s.budget = 50;
  s.start = Point::Constant(4, 0.25);
  const auto a = cmaes(f, s);
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first[0], s.start);
  EXPECT_EQ(sizes[0], 9u);  // the start + lambda = 4 + floor(3 ln 4) = 8
  EXPECT_EQ(a.evaluations, 50u);
  sizes.clear();
  const auto b = cmaes(f, s);
  EXPECT_EQ(a.best, b.best);
}

TEST(TuneCmaes, ReflectsIntoTheCube) {
  Point x(4);
  x << -0.25, 1.25, 0.5, 2.5;
  const Point r = reflect_unit(x);
  EXPECT_DOUBLE_EQ(r[0], 0.25);
  EXPECT_DOUBLE_EQ(r[1], 0.75);
  EXPECT_DOUBLE_EQ(r[2], 0.5);
  EXPECT_DOUBLE_EQ(r[3], 0.5);
}

}  // namespace dvp::tune
