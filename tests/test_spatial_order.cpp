// Grain ids in strips: the order is strip by strip, each by x, and a
// generated gas gets it, so that any range of consecutive ids is a band of
// the cell (what the threads' shares of the step and the log's id deltas
// rely on).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "grainlog/engine/packings/packing_generation.h"
#include "spatial_order.h"

using namespace grainlog;

TEST(StripOrder, SortsByStripThenByXThenByIndex) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> x(500), y(500);
  for (size_t k = 0; k < x.size(); ++k) {
    x[k] = k % 7 == 0 ? 0.5 : unit(rng);  // ties in x, broken by index
    y[k] = unit(rng);
  }
  const int strips = 9;
  const std::vector<uint32_t> order = stripOrder(x, y, strips);
  std::vector<uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (uint32_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k) << "not a permutation";
  const auto strip = [&](uint32_t k) { return static_cast<int>(std::floor(y[k] * strips)); };
  for (size_t n = 1; n < order.size(); ++n) {
    const uint32_t a = order[n - 1], b = order[n];
    ASSERT_LE(strip(a), strip(b)) << "at " << n;
    if (strip(a) != strip(b)) continue;
    ASSERT_LE(x[a], x[b]) << "at " << n;
    if (x[a] == x[b]) {
      ASSERT_LT(a, b) << "at " << n;
    }
  }
}

TEST(StripOrder, AGeneratedGasHasItsIdsInStrips) {
  Grains g(polydisperseRadii(4000, 3.0, 11), 1.0);
  placeRandomGas(g, 0.4, 11);
  const auto& sx = g.state.sx;
  const auto& sy = g.state.sy;
  // Strip by strip: x rises along the ids except where a strip begins.
  std::vector<size_t> starts{0};
  for (size_t k = 1; k < g.size(); ++k)
    if (sx[k] < sx[k - 1]) starts.push_back(k);
  starts.push_back(g.size());
  const size_t strips = starts.size() - 1;
  ASSERT_GT(strips, 10u);
  ASSERT_LT(strips, 100u);
  // Each run of rising x is one strip: a band 1/strips high or less, above
  // the one before.
  double previous_top = 0.0;
  for (size_t s = 0; s < strips; ++s) {
    const auto [lo, hi] = std::minmax_element(sy.begin() + starts[s], sy.begin() + starts[s + 1]);
    EXPECT_LT(*hi - *lo, 1.0 / static_cast<double>(strips)) << "strip " << s;
    EXPECT_GE(*lo, previous_top) << "strip " << s;
    previous_top = *hi;
  }
}
