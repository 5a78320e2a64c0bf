#include "grainlog/engine/spatial_order.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace grainlog {

uint64_t hilbertIndex(double x, double y) {
  constexpr uint32_t kSide = 1u << 16;
  auto cell = [](double v) {
    const double c = std::floor(v * kSide);
    return static_cast<uint32_t>(std::clamp(c, 0.0, static_cast<double>(kSide - 1)));
  };
  uint32_t ix = cell(x), iy = cell(y);
  uint64_t d = 0;
  // The classic quadrant walk: at each scale, add the quadrant's offset and
  // rotate the sub-square so the curve stays continuous.
  for (uint32_t s = kSide / 2; s > 0; s /= 2) {
    const uint32_t rx = (ix & s) ? 1 : 0, ry = (iy & s) ? 1 : 0;
    d += static_cast<uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        ix = kSide - 1 - ix;
        iy = kSide - 1 - iy;
      }
      std::swap(ix, iy);
    }
  }
  return d;
}

std::vector<uint32_t> hilbertOrder(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<uint64_t> key(x.size());
  for (size_t k = 0; k < x.size(); ++k) key[k] = hilbertIndex(x[k], y[k]);
  std::vector<uint32_t> order(x.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key[a] < key[b]; });
  return order;
}

}  // namespace grainlog
