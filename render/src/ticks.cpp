#include "dvp/render/ticks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace dvp::render {
namespace {

// Decimals that show `step` exactly (up to 6): 0 for 5, 1 for 0.5, 2 for 0.25.
int decimals_for(double step) {
  if (!(step > 0.0)) return 0;
  int d = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  const double scaled = step * std::pow(10.0, d);
  if (std::abs(scaled - std::round(scaled)) > 1e-6) ++d;  // 2.5 x 10^k
  return std::min(d, 6);
}

}  // namespace

double nice_step(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

std::string tick_label(double v, double step) {
  std::string s = fmt::format("{:.{}f}", v, decimals_for(step));
  if (s.starts_with('-') && s.find_first_not_of("-0.") == std::string::npos)
    s.erase(0, 1);  // "-0.0"
  return s;
}

}  // namespace dvp::render
