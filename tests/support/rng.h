// A small seeded random source. std::uniform_*_distribution are not
// specified bit for bit, so the tests derive their numbers from mt19937's raw
// output, which is: the same seed gives the same cases everywhere.
#pragma once

#include <cstdint>
#include <random>

namespace fgltest {

class Rng {
 public:
  explicit Rng(uint32_t seed) : gen_(seed) {}

  uint32_t bits() { return uint32_t(gen_()); }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    const double u = double(bits() >> 5) * (1.0 / 134217728.0);  // 27 bits in [0,1)
    return lo + (hi - lo) * u;
  }
  // Uniform integer in [0, n).
  int below(int n) { return int(uint64_t(bits()) * uint64_t(n) >> 32); }
  // Uniform integer in [lo, hi].
  int64_t between(int64_t lo, int64_t hi) {
    const uint64_t span = uint64_t(hi - lo) + 1;
    const uint64_t r = (uint64_t(bits()) << 32) | bits();
    return lo + int64_t(r % span);
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  double sign() { return chance(0.5) ? 1.0 : -1.0; }

 private:
  std::mt19937 gen_;
};

}  // namespace fgltest
