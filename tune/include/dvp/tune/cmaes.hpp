#pragma once
// CMA-ES, the (mu/mu_w, lambda) evolution strategy with covariance matrix adaptation,
// as in Hansen's tutorial ("The CMA Evolution Strategy: A Tutorial", 2016, Fig. 6 with
// its default parameters): the usual strong baseline for a few dozen continuous
// parameters, here for the weight landscape of IV.B. Samples outside the unit cube are
// reflected into it before they are scored, and the reflected point enters the update.
// The first batch also scores the start point (the shipped weights), so the result is
// never worse than it on the objective.
#include "dvp/tune/search.hpp"

namespace dvp::tune {

struct CmaesOptions {
  std::size_t population = 0;  // lambda; 0: 4 + floor(3 ln n)
  double sigma = 0.2;          // initial step size, unit-cube coordinates
};

SearchResult cmaes(const BatchObjective& objective, const SearchOptions& search,
                   const CmaesOptions& options = {});

// Reflects x into [0, 1] coordinate by coordinate (for tests).
Point reflect_unit(Point x);

}  // namespace dvp::tune
