#pragma once
// Twiddle (ref. [9], Thrun), the one search the paper uses twice: over each planning
// update's control changes (II.B) and over the cost weights (IV.B.3). Each variable in
// turn takes a trial step and the whole cost is evaluated again; a step that lowers it
// is kept and amplified, a failing one is undone, then reversed and diminished. It has
// converged when the sum of |step| falls below the tolerance. It needs no gradient,
// continuity or differentiability of the cost.
//
// The two users differ only in what a policy says: when to stop before convergence
// (the planner's evaluation cap, the tuner's budget), where a trial step lands (the
// tuner keeps weights in the unit cube), and what happens between passes and steps
// (the tuner scores its point on a new sample after each pass and reports every step).
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <type_traits>

namespace dvp {

struct TwiddleSteps {
  double tolerance = 0.05;  // on sum |step|, in the variables' own units
  double grow = 1.5;        // factor on a step that improved the cost
  double shrink = 0.5;      // factor on a step that did not (its sign flips too)
};

// What a policy may say; each default is the planner's.
struct TwiddlePolicy {
  bool more() const { return true; }                 // evaluations left
  double land(double value) const { return value; }  // where a trial step lands
  void before_pass(std::size_t /*pass*/, double& /*best*/) {}
  void after_step(double /*best*/) {}  // after the first evaluation and after each step's
};

inline double total_step(std::span<const double> step) {
  double s = 0.0;
  for (double d : step) s += std::abs(d);
  return s;
}

// Twiddles `x` in place from the values it holds; `step` holds each variable's first
// step, sign included, and is left at the last steps. Returns the cost at the final `x`.
// A cost callable as cost(x, bound) is told the cost to beat: a step is kept only when
// its cost is below `bound`, so any value >= bound decides the same where the true cost
// is not (the planner stops summing once its terms reach it). The first call's bound is
// +infinity, so the cost returned is always a true one. A template on the cost and the
// policy, so the planner's inner loop makes no indirect call and allocates nothing.
template <typename Cost, typename Policy>
double twiddle_passes(Cost&& cost, std::span<double> x, std::span<double> step,
                      const TwiddleSteps& steps, Policy& policy) {
  auto evaluate = [&](double bound) {
    if constexpr (std::is_invocable_v<Cost&, std::span<const double>, double>) {
      return cost(std::span<const double>(x), bound);
    } else {
      return cost(std::span<const double>(x));
    }
  };
  double best = evaluate(std::numeric_limits<double>::infinity());
  policy.after_step(best);
  for (std::size_t pass = 0; total_step(step) > steps.tolerance && policy.more(); ++pass) {
    policy.before_pass(pass, best);
    for (std::size_t i = 0; i < x.size() && policy.more(); ++i) {
      const double kept = x[i];
      x[i] = policy.land(kept + step[i]);
      const double c = evaluate(best);
      if (c < best) {
        best = c;
        step[i] *= steps.grow;
      } else {
        x[i] = kept;
        step[i] *= -steps.shrink;
      }
      policy.after_step(best);
    }
  }
  return best;
}

}  // namespace dvp
