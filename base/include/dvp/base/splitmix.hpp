#pragma once
// splitmix64 (Steele, Lea & Flood 2014; the reference code of xoshiro's authors): a
// 64-bit state advanced by a constant and a fixed finaliser, so a stream depends on
// nothing but its seed, on any machine. The generator (IV.B.1) draws streams; the
// planner's noise and the V2V loss draw one value per key, so a draw does not
// depend on the order in which threads make them.
#include <cstdint>
#include <initializer_list>

namespace dvp {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [0, 1): the top 53 bits as a double's mantissa, exact on any IEEE machine.
constexpr double unit_of(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    state_ += kGolden;
    return mix64(state_);
  }
  double unit() { return unit_of(next()); }

 private:
  std::uint64_t state_;
};

// 64 bits for `seed` and a tuple of keys (for example a purpose, a step and a vehicle),
// each folded in as one splitmix64 step.
inline std::uint64_t keyed_bits(std::uint64_t seed, std::initializer_list<std::uint64_t> keys) {
  std::uint64_t h = mix64(seed + kGolden);
  for (const std::uint64_t k : keys) h = mix64(h + kGolden + k);
  return h;
}
// One uniform draw in [0, 1) for them.
inline double keyed_unit(std::uint64_t seed, std::initializer_list<std::uint64_t> keys) {
  return unit_of(keyed_bits(seed, keys));
}

}  // namespace dvp
