// Orders points in horizontal strips of the unit square, each strip by x:
// points close in the order are close in space, and any cut of the order
// into consecutive ranges is a few straight boundaries whose points are
// consecutive too. Grain ids (and storage) follow it, so that contacting
// grains have close ids (small id deltas in the log), the contact loop's
// memory accesses stay local, and the grains that two threads' shares of
// the step both touch sit on few cache lines (docs/performance.md).
#pragma once

#include <cstdint>
#include <vector>

namespace grainlog {

// The indices of the points (x, y in [0, 1)) sorted by strip (y * strips,
// rounded down), then by x, then by index.
std::vector<uint32_t> stripOrder(const std::vector<double>& x, const std::vector<double>& y, int strips);

}  // namespace grainlog
