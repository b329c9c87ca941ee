#include "dvp/tune/genetic.hpp"

#include <gtest/gtest.h>

#include "dvp/tune/random_search.hpp"
#include "functions.hpp"

namespace dvp::tune {

TEST(TuneGenetic, FindsTheShiftedSphereMinimum) {
  const Point c = test::centre_point(5);
  SearchOptions s;
  s.budget = 1600;
  s.seed = 11;
  s.start = Point::Constant(5, 0.9);
  GeneticOptions g;
  g.population = 32;
  const auto r = genetic(test::batch_of([&](const Point& x) { return test::sphere(x, c); }), s, g);
  EXPECT_LE(r.evaluations, s.budget);
  EXPECT_LT(r.best_value, 2e-3);
  EXPECT_LT((r.best - c).norm(), 0.05);
}

TEST(TuneGenetic, BeatsItsStartOnRastriginAndIsDeterministic) {
  const Point c = test::centre_point(3);
  auto f = [&](const Point& x) { return test::rastrigin(x, c); };
  SearchOptions s;
  s.budget = 1200;
  s.seed = 5;
  s.start = Point::Constant(3, 0.95);
  GeneticOptions g;
  g.population = 30;
  const auto a = genetic(test::batch_of(f), s, g);
  const auto b = genetic(test::batch_of(f), s, g);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.best_value, b.best_value);
  // Far below the start, and below random search at the same budget (the floor).
  EXPECT_LT(a.best_value, 0.1 * f(s.start));
  const auto r = random_search(test::batch_of(f), s);
  EXPECT_LT(a.best_value, r.best_value);
}

TEST(TuneGenetic, DynamicNicheSharingSplitsAPopulationIntoItsPeaks) {
  // Two clusters far apart: two peaks, each niche's members share their fitness.
  std::vector<Point> ranked;
  for (double x : {0.10, 0.90, 0.11, 0.91, 0.12, 0.5}) ranked.push_back(Point::Constant(1, x));
  GeneticOptions g;
  g.niche_radius = 0.1;
  g.niches = 2;
  std::vector<std::size_t> peaks;
  const auto shared = shared_fitness(ranked, g, &peaks);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_EQ(peaks[0], 0u);
  EXPECT_EQ(peaks[1], 1u);
  // Ranking fitness 6/6 shared over the 3 members of the first niche.
  EXPECT_DOUBLE_EQ(shared[0], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(shared[1], (5.0 / 6.0) / 2.0);
  // 0.5 is in no niche and alone within the radius: standard sharing count 1.
  EXPECT_DOUBLE_EQ(shared[5], 1.0 / 6.0);
}

}  // namespace dvp::tune
