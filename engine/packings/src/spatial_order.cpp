#include "spatial_order.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace grainlog {

std::vector<uint32_t> stripOrder(const std::vector<double>& x, const std::vector<double>& y, int strips) {
  const int count = std::max(1, strips);
  std::vector<int> strip(y.size());
  for (size_t k = 0; k < y.size(); ++k) strip[k] = std::clamp(static_cast<int>(std::floor(y[k] * count)), 0, count - 1);
  std::vector<uint32_t> order(x.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return strip[a] != strip[b] ? strip[a] < strip[b] : x[a] < x[b]; });
  return order;
}

}  // namespace grainlog
