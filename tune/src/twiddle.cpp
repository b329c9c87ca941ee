#include "dvp/tune/twiddle.hpp"

#include <algorithm>
#include <cmath>

namespace dvp::tune {

SearchResult twiddle(const BatchObjective& objective, const SearchOptions& search,
                     const TwiddleOptions& options) {
  History history(search, objective);
  const auto n = static_cast<std::size_t>(search.start.size());
  Point x = clamp_unit(search.start);
  std::vector<double> step(n, options.initial_step);
  auto total_step = [&] {
    double s = 0.0;
    for (double d : step) s += std::abs(d);
    return s;
  };
  std::size_t pass = 0;
  std::size_t sample = options.stochastic ? 1 : 0;
  double value = history.evaluate({x}, sample, false).front();
  history.report(x, value);
  bool converged = total_step() <= options.tolerance;
  while (!converged && history.left() > 0) {
    if (options.stochastic && pass > 0) {
      // IV.B.1: a new scenario after each pass; the current point is scored on it first.
      sample = pass + 1;
      value = history.evaluate({x}, sample, false).front();
      history.report(x, value);
    }
    for (std::size_t i = 0; i < n && history.left() > 0; ++i) {
      const double kept = x[static_cast<Eigen::Index>(i)];
      Point trial = x;
      trial[static_cast<Eigen::Index>(i)] = std::clamp(kept + step[i], 0.0, 1.0);
      const double v = history.evaluate({trial}, sample, false).front();
      if (v < value) {
        x = trial;
        value = v;
        step[i] *= options.grow;
      } else {
        step[i] *= -options.shrink;
      }
      history.report(x, value);
    }
    ++pass;
    converged = total_step() <= options.tolerance;
  }
  SearchResult r = history.result();
  // The result is where Twiddle ended (in stochastic mode its value is on the last sample).
  r.best = x;
  r.best_value = value;
  r.converged = converged;
  return r;
}

}  // namespace dvp::tune
