#pragma once
// Twiddle over the weights (IV.B.3; the paper's reference [9], Thrun), the procedure the
// paper tried and found not to converge: each coordinate in turn takes a trial step; a
// step that lowers the objective is kept and amplified, otherwise it is undone,
// reversed and diminished. Converged when the sum of |step| falls below the tolerance.
//
// `stochastic` is the paper's scheme (IV.B.1, "a form of stochastic gradient
// descent"): after each pass through the parameters a new sample is presented (the
// objective is called with sample = pass + 1, and the caller scores on that pass's
// scenarios), and the current point is scored again on it before the pass's steps.
// Otherwise every evaluation uses the full objective (sample 0). One point per batch:
// Twiddle is sequential.
#include "dvp/tune/search.hpp"

namespace dvp::tune {

struct TwiddleOptions {
  double initial_step = 0.1;  // in unit-cube coordinates, for every weight
  double grow = 1.5;          // a step that improved (as the planner's Twiddle, II.B)
  double shrink = 0.5;        // a step that did not; its sign flips too
  double tolerance = 1e-3;    // sum of |step| at convergence
  bool stochastic = true;
};

SearchResult twiddle(const BatchObjective& objective, const SearchOptions& search,
                     const TwiddleOptions& options = {});

}  // namespace dvp::tune
