#pragma once
// The planner's Twiddle (II.B): the search of dvp/base/twiddle.hpp over a planning
// update's control changes, stopped after max_evaluations cost evaluations.
#include <span>
#include <vector>

#include "dvp/base/twiddle.hpp"

namespace dvp::sim {

struct TwiddleOptions {
  double tolerance = 0.05;     // on sum |step|, in the variables' own units
  double grow = 1.5;           // factor on a step that improved the cost
  double shrink = 0.5;         // factor on a step that did not (its sign flips too)
  int max_evaluations = 4000;  // a hard stop; a run that hits it is still usable
};

// Twiddles `x` in place (dvp::twiddle_passes) and adds the evaluations made to
// `evaluations`; `step` holds each variable's first step, sign included (the steering
// hint of II.B is a sign choice here).
template <typename Cost>
double twiddle_in_place(Cost&& cost, std::span<double> x, std::span<double> step,
                        const TwiddleOptions& options, int& evaluations) {
  // Every evaluation is followed by after_step, so counting those counts evaluations.
  struct Capped : TwiddlePolicy {
    int made = 0;
    int max = 0;
    bool more() const { return made < max; }
    void after_step(double) { ++made; }
  } policy;
  policy.max = options.max_evaluations;
  const double best =
      twiddle_passes(cost, x, step, {options.tolerance, options.grow, options.shrink}, policy);
  evaluations += policy.made;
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
