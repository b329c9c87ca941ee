#include "dvp/tune/random_search.hpp"

#include <algorithm>

#include "dvp/tune/random.hpp"

namespace dvp::tune {

SearchResult random_search(const BatchObjective& objective, const SearchOptions& search,
                           const RandomSearchOptions& options) {
  History history(search, objective);
  Rng rng(search.seed);
  const auto n = search.start.size();
  bool first = true;
  while (history.left() > 0) {
    std::vector<Point> batch;
    if (first) batch.push_back(search.start);
    first = false;
    while (batch.size() < std::max<std::size_t>(options.batch, 1)) {
      Point x(n);
      for (Eigen::Index i = 0; i < n; ++i) x[i] = rng.uniform();
      batch.push_back(x);
    }
    history.evaluate(batch);
  }
  return history.result();
}

}  // namespace dvp::tune
