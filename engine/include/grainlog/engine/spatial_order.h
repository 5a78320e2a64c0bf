// Orders points along a Hilbert curve over the unit square: points close
// on the curve are close in space. Grain ids follow it, so that contacting
// grains have close ids (small id deltas in the log) and close storage
// (cache lines shared in the contact loop).
#pragma once

#include <cstdint>
#include <vector>

namespace grainlog {

// Position on the Hilbert curve of order 16 of the point (x, y) in [0, 1)^2.
uint64_t hilbertIndex(double x, double y);

// The indices of the points sorted by hilbertIndex (ties by index).
std::vector<uint32_t> hilbertOrder(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace grainlog
