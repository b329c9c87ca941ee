#pragma once
// What both random-scenario styles (generate.hpp) draw with: the generator's stream and
// the rounding of what it writes.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dvp/base/splitmix.hpp"
#include "dvp/record/generate.hpp"
#include "dvp/record/geometry.hpp"
#include "dvp/record/limits.hpp"
#include "toml_write.hpp"

namespace dvp::record::generate_draw {

// The generator's stream (splitmix.hpp) with the draws the ranges need.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : stream_(seed) {}
  double unit() { return stream_.unit(); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double uniform(limits::Range r) { return uniform(r.min, r.max); }
  // Uniform in lo..hi (inclusive); the ranges here are a few values wide.
  int integer(int lo, int hi) { return lo + static_cast<int>(unit() * (hi - lo + 1)); }
  bool chance(double p) { return unit() < p; }

 private:
  SplitMix64 stream_;
};

// To 0.01 (m or m/s), and never -0 (so "-0.0" is never written).
inline double centi(double v) { return std::round(v * 100.0) / 100.0 + 0.0; }

using detail::toml_float;

struct Drawn {
  bool mev = true;
  int lane = 0;
  bool at_centre = true;
  double x = 0.0;
  double y = 0.0;
  double speed = 0.0;
};

struct Layout {
  int lanes = 0;
  double lane_width_m = 0.0;
  std::vector<Drawn> vehicles;  // MEVs first
};

inline OrientedBox box_of(const Drawn& d) {
  return {{d.x, d.y}, 0.0, generate_ranges::kLengthM / 2, generate_ranges::kWidthM / 2};
}

// generate.hpp's safe start for one pair (both at heading 0, of the ranges' size) in a
// run of duration_s.
inline bool safe_start(const Drawn& a, const Drawn& b, double duration_s) {
  if (std::abs(a.y - b.y) >= generate_ranges::kWidthM + generate_ranges::kSideClearanceM)
    return true;
  const Drawn& behind = a.x <= b.x ? a : b;
  const Drawn& ahead = a.x <= b.x ? b : a;
  const double gap = ahead.x - behind.x - generate_ranges::kLengthM;
  const double closing = std::max(0.0, behind.speed - ahead.speed);
  // Two HDVs hold their speeds for the whole run.
  if (!behind.mev && !ahead.mev) return gap >= closing * duration_s + generate_ranges::kMinGapM;
  // The gap closes by the area under the relative speed, falling linearly to 0.
  return gap >=
         closing * closing / (2 * generate_ranges::kSafeStartDecelMps2) + generate_ranges::kMinGapM;
}

// At the lane's centre, or (generate_ranges' chance) offset from it.
inline void place_laterally(Drawn& d, const Road& road, Rng& rng) {
  d.at_centre = !rng.chance(generate_ranges::kLateralOffsetChance);
  const double centre = road.lane_centre_m(d.lane);
  d.y = d.at_centre ? centre
                    : centi(centre + rng.uniform(-generate_ranges::kLateralOffsetM,
                                                 generate_ranges::kLateralOffsetM));
}

// The `length_m` and `width_m` lines of every drawn vehicle.
inline std::string size_toml() {
  return fmt::format("length_m = {}\nwidth_m = {}\n", toml_float(generate_ranges::kLengthM),
                     toml_float(generate_ranges::kWidthM));
}

// A drawn vehicle's `lane` (or `y`, with its offset from the lane centre), `x`, `speed`
// and size.
inline std::string drawn_toml(const Drawn& v, const Road& road) {
  std::string t = v.at_centre ? fmt::format("lane = {}\n", v.lane)
                              : fmt::format("y = {}  # lane {} centre {:+}\n", toml_float(v.y),
                                            v.lane, centi(v.y - road.lane_centre_m(v.lane)));
  t += fmt::format("x = {}\nspeed = {}\n", toml_float(v.x), toml_float(v.speed));
  return t + size_toml();
}
}  // namespace dvp::record::generate_draw
