// Seeded random numbers that are the same on every platform:
// std::mt19937_64 is fully specified, std's distributions are not, so the
// conversion to [0, 1) is ours.
#pragma once

#include <cstdint>
#include <random>

namespace grainlog {

class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace grainlog
