#pragma once
// Random search at the same budget, the floor every other tuner must beat (and what the
// shipped weights came from, scripts/tune_weights.py): the start point, then points
// drawn uniformly from the unit cube, `batch` at a time.
#include "dvp/tune/search.hpp"

namespace dvp::tune {

struct RandomSearchOptions {
  std::size_t batch = 8;
};

SearchResult random_search(const BatchObjective& objective, const SearchOptions& search,
                           const RandomSearchOptions& options = {});

}  // namespace dvp::tune
