#include "dvp/tune/twiddle.hpp"

#include <algorithm>
#include <span>
#include <vector>

#include "dvp/base/twiddle.hpp"

namespace dvp::tune {

SearchResult twiddle(const BatchObjective& objective, const SearchOptions& search,
                     const TwiddleOptions& options) {
  History history(search, objective);
  const auto n = static_cast<std::size_t>(search.start.size());
  Point x = clamp_unit(search.start);
  std::vector<double> step(n, options.initial_step);
  // The budget, the unit cube, and in stochastic mode (IV.B.1) a new sample after each
  // pass, on which the current point is scored first; every step is reported.
  struct Budgeted : TwiddlePolicy {
    History& history;
    Point& x;
    bool stochastic;
    std::size_t sample;
    bool more() const { return history.left() > 0; }
    double land(double v) const { return std::clamp(v, 0.0, 1.0); }
    void before_pass(std::size_t pass, double& best) {
      if (!stochastic || pass == 0) return;
      sample = pass + 1;
      best = history.evaluate({x}, sample, false).front();
      history.report(x, best);
    }
    void after_step(double best) { history.report(x, best); }
  } policy{{}, history, x, options.stochastic, options.stochastic ? 1u : 0u};
  auto cost = [&](std::span<const double>) {
    return history.evaluate({x}, policy.sample, false).front();
  };
  const double value = twiddle_passes(cost, std::span<double>(x.data(), n), step,
                                      {options.tolerance, options.grow, options.shrink}, policy);
  SearchResult r = history.result();
  // The result is where Twiddle ended (in stochastic mode its value is on the last sample).
  r.best = x;
  r.best_value = value;
  r.converged = total_step(step) <= options.tolerance;
  return r;
}

}  // namespace dvp::tune
