#pragma once
// The tuners' one source of randomness: a seeded 64-bit Mersenne Twister with uniform
// and normal draws written out here (not std::uniform_real_distribution or
// std::normal_distribution, whose algorithms differ between standard libraries), so a
// seed gives the same search on every machine.
#include <cstdint>
#include <random>

namespace dvp::tune {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1), 53 random bits.
  double uniform();
  // Uniform integer in [0, n), n >= 1.
  std::uint64_t below(std::uint64_t n);
  // Standard normal (Box-Muller; the spare value is kept for the next call).
  double normal();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace dvp::tune
