#include "dvp/tune/random_search.hpp"

#include <gtest/gtest.h>

#include "dvp/tune/cmaes.hpp"
#include "functions.hpp"

namespace dvp::tune {

TEST(TuneRandomSearch, StartsAtTheStartKeepsTheBestAndIsTheFloor) {
  const Point c = test::centre_point(6);
  auto f = [&](const Point& x) { return test::sphere(x, c); };
  SearchOptions s;
  s.budget = 300;
  s.seed = 2;
  s.start = c;  // the start is the minimum: nothing can beat it
  auto r = random_search(test::batch_of(f), s);
  EXPECT_EQ(r.evaluations, 300u);
  EXPECT_EQ(r.best, c);
  EXPECT_EQ(r.best_value, 0.0);
  s.start = Point::Constant(6, 0.95);
  r = random_search(test::batch_of(f), s);
  EXPECT_LT(r.best_value, f(s.start));
  // CMA-ES at the same budget does far better: random search is the floor.
  const auto e = cmaes(test::batch_of(f), s);
  EXPECT_LT(e.best_value * 10.0, r.best_value);
}

}  // namespace dvp::tune
