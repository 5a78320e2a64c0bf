// A bootstrap's error bars: the standard deviation of each of a fit's N
// parameters over the resamples that gave a valid fit (collapse_fit.h,
// power_law_fit.h).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace grainlog::reanalysis {

template <size_t N>
class BootstrapSpread {
 public:
  void add(const std::array<double, N>& parameters) {
    for (size_t p = 0; p < N; ++p) {
      sum_[p] += parameters[p];
      sum2_[p] += parameters[p] * parameters[p];
    }
    ++count_;
  }
  int count() const { return count_; }
  // Zero while fewer than two resamples were added.
  std::array<double, N> deviations() const {
    std::array<double, N> d{};
    if (count_ < 2) return d;
    const double n = count_;
    for (size_t p = 0; p < N; ++p) d[p] = std::sqrt(std::max(0.0, sum2_[p] / n - (sum_[p] / n) * (sum_[p] / n)));
    return d;
  }

 private:
  std::array<double, N> sum_{}, sum2_{};
  int count_ = 0;
};

}  // namespace grainlog::reanalysis
