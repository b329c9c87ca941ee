#pragma once
// Axis ticks, one rule for the figures' road axes (compose.cpp) and the report's plots
// (reports/plot_svg.cpp): steps of 1, 2, 2.5 or 5 times a power of ten, labels with
// just enough decimals to tell neighbouring ticks apart.
#include <string>

namespace dvp::render {

// The smallest nice step (1, 2, 2.5, 5 or 10 x 10^k) at least `raw` (> 0).
double nice_step(double raw);

// Tick value `v` on an axis stepping by `step`, e.g. "2.5", "-10", never "-0".
std::string tick_label(double v, double step);

}  // namespace dvp::render
