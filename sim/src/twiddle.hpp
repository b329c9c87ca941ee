#pragma once
// The Twiddle solver (II.B, ref. [9]): step each variable in turn and re-evaluate the
// whole cost; an improving step is kept and amplified, a failing one is undone, then
// reversed and diminished. Converged when the sum of |step| falls below `tolerance`.
// Needs no gradient, continuity or differentiability of the cost.
#include <functional>
#include <span>
#include <vector>

namespace dvp::sim {

struct TwiddleOptions {
  double tolerance = 0.05;     // on sum |step|, in the variables' own units
  double grow = 1.5;           // factor on a step that improved the cost
  double shrink = 0.5;         // factor on a step that did not (its sign flips too)
  int max_evaluations = 4000;  // a hard stop; a run that hits it is still usable
};

struct TwiddleResult {
  std::vector<double> x;
  double cost = 0.0;
  int evaluations = 0;
};

// `initial_steps` gives each variable's first step, sign included (the steering hint of
// II.B is a sign choice here).
TwiddleResult twiddle(const std::function<double(std::span<const double>)>& cost, std::span<const double> x0,
                      std::span<const double> initial_steps, const TwiddleOptions& options = {});

}  // namespace dvp::sim
