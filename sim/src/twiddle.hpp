#pragma once
// The Twiddle solver (II.B, ref. [9]): step each variable in turn and re-evaluate the
// whole cost; an improving step is kept and amplified, a failing one is undone, then
// reversed and diminished. Converged when the sum of |step| falls below `tolerance`.
// Needs no gradient, continuity or differentiability of the cost.
#include <cmath>
#include <limits>
#include <span>
#include <type_traits>
#include <vector>

namespace dvp::sim {

struct TwiddleOptions {
  double tolerance = 0.05;     // on sum |step|, in the variables' own units
  double grow = 1.5;           // factor on a step that improved the cost
  double shrink = 0.5;         // factor on a step that did not (its sign flips too)
  int max_evaluations = 4000;  // a hard stop; a run that hits it is still usable
};

// Twiddles `x` in place from the values it holds; `step` holds each variable's first
// step, sign included (the steering hint of II.B is a sign choice here), and is left at
// the last steps. Returns the cost at the final `x` and adds the evaluations made to
// `evaluations`. A template on the cost, so the planner's inner loop makes no indirect
// call and allocates nothing.
//
// A cost callable as cost(x, bound) is told the cost to beat: a step is kept only when
// its cost is below `bound`, so where the true cost is not, any value >= bound decides
// the same (the planner stops summing once its non-negative terms reach it).
// The first call's bound is +infinity, so the cost returned is always a true one.
template <typename Cost>
double twiddle_in_place(Cost&& cost, std::span<double> x, std::span<double> step,
                        const TwiddleOptions& options, int& evaluations) {
  auto evaluate = [&](double bound) {
    if constexpr (std::is_invocable_v<Cost&, std::span<const double>, double>) {
      return cost(std::span<const double>(x), bound);
    } else {
      return cost(std::span<const double>(x));
    }
  };
  double best = evaluate(std::numeric_limits<double>::infinity());
  int made = 1;
  auto total_step = [&] {
    double s = 0.0;
    for (double d : step) s += std::abs(d);
    return s;
  };
  while (total_step() > options.tolerance && made < options.max_evaluations) {
    for (std::size_t i = 0; i < x.size() && made < options.max_evaluations; ++i) {
      const double kept = x[i];
      x[i] = kept + step[i];
      const double c = evaluate(best);
      ++made;
      if (c < best) {
        best = c;
        step[i] *= options.grow;
      } else {
        x[i] = kept;
        step[i] *= -options.shrink;
      }
    }
  }
  evaluations += made;
  return best;
}

struct TwiddleResult {
  std::vector<double> x;
  double cost = 0.0;
  int evaluations = 0;
};

// The same from `x0`, returning the solution.
template <typename Cost>
TwiddleResult twiddle(Cost&& cost, std::span<const double> x0,
                      std::span<const double> initial_steps, const TwiddleOptions& options = {}) {
  TwiddleResult r{std::vector<double>(x0.begin(), x0.end()), 0.0, 0};
  std::vector<double> step(initial_steps.begin(), initial_steps.end());
  r.cost = twiddle_in_place(cost, r.x, step, options, r.evaluations);
  return r;
}

}  // namespace dvp::sim
