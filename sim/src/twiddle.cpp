#include "twiddle.hpp"

#include <cmath>

namespace dvp::sim {

TwiddleResult twiddle(const std::function<double(std::span<const double>)>& cost, std::span<const double> x0,
                      std::span<const double> initial_steps, const TwiddleOptions& options) {
  TwiddleResult r{std::vector<double>(x0.begin(), x0.end()), 0.0, 0};
  std::vector<double> step(initial_steps.begin(), initial_steps.end());
  r.cost = cost(r.x);
  r.evaluations = 1;
  auto total_step = [&] {
    double s = 0.0;
    for (double d : step) s += std::abs(d);
    return s;
  };
  while (total_step() > options.tolerance && r.evaluations < options.max_evaluations) {
    for (std::size_t i = 0; i < r.x.size() && r.evaluations < options.max_evaluations; ++i) {
      const double kept = r.x[i];
      r.x[i] = kept + step[i];
      const double c = cost(r.x);
      ++r.evaluations;
      if (c < r.cost) {
        r.cost = c;
        step[i] *= options.grow;
      } else {
        r.x[i] = kept;
        step[i] *= -options.shrink;
      }
    }
  }
  return r;
}

}  // namespace dvp::sim
